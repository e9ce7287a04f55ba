a | b.
a :- b.
b :- a.

#minimize {1,a : a; 1,b : b}.
