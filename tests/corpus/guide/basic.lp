#program preference.
:- not better(P), optimize(P).
