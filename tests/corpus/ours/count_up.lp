% The shape of queens2.lp's num/1 (values made by X+1), small enough for every oracle.
num(1).
num(X+1) :- num(X), X < 3.
{ pick(X) } :- num(X).
:- pick(X), pick(X+1).
