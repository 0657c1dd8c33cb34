# lib/sim: the truth simulator and the scripted pilot.
aloft_add_part(sim)
