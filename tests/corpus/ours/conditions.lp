% Conditional literals, double negation and #true/#false.
item(1..3). { pick(X) : item(X) }.
all :- pick(X) : item(X).
none :- not pick(X) : item(X).
maybe :- not not pick(2).
:- pick(1), pick(3), #true.
never :- #false.
