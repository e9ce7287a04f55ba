#program guess.
1 { a(1..2) }.

#program check.
:- not a(1).
