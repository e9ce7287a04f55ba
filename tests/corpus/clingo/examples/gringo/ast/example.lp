#show q/1.
#show r(X) : q(X).

#external z(X) : q(X).

{p(a;b;c)}.
q(X) :- p(X).
