a(1).


#program acid(k).

b(k).
c(X,k) :- a(X).


#program base.

a(2).
