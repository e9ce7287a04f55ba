{ p(a,X); p(b,X) } >= 1 :- X=1..3.
:~ p(X,Y). [1,X,Y]

#heuristic p(X,Y). [1,true]
