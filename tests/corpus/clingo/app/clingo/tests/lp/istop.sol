Step: 1
UNSAT
