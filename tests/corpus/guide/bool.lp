#true.
not #false.
not not #true.
:- #false.
:- not #true.
:- not not #false.

