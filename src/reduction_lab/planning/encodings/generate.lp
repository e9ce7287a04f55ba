% Planning: exactly one action per step (the CLMASP paper's Listing, line 13).
#program step(t).
1 { occurs(A,t) : action_of(A) } 1.
