p(1). p(2). p(3).
#external q(X) : p(X).
q(1).
r(X) :- q(X).
