% Replaying a script: the action terms to consider are the script's own.
#program base.
candidate(A) :- occurs(A,_).
