% Preconditions as constraints: no action occurs whose precondition fails.
#program step(t).
:- violated(_,t,_).
