# lib/planning: the planners (forward search, compute-aware, finish reflex) and their pieces.
aloft_add_part(planning)
