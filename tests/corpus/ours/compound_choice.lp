% The shape of consequences/example.lp (a choice variable over compound terms p(1), p(2)),
% small enough for every oracle.
atom(p(1..2);q).
{ holds(X) : atom(X) } 2.
holds(p(X)) :- holds(p(X-1)), atom(p(X)), holds(q).
