p(1).
{ p(3) }.
#external p(1..3).

q(X) :- p(X).
