#project p(X).
#show p/1.

1 { p(1..2) } 1.
1 { q(1..2) } 1.
