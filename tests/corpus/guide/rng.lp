p(1,3).
p(5,10).
rng(X,Y,@rng(X,Y)) :- p(X,Y).
