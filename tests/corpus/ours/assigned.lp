% A value made by an assignment and used in a body only (it occurs in no atom of the
% least model that the rule's variable is bound to): Y must still range over 4.
n(1..3).
big(X) :- n(X), Y = X + 1, Y > 3.
{ sel(X) } :- big(X).
