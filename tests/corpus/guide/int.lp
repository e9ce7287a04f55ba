size(3).
grid(1..S,1..S) :- size(S).
