#program acid(k).

#external d(X,k) : c(X,k).

e(X,k) :- d(X,k).
