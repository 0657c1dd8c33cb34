# aloft-sim; see tools/sim/.
