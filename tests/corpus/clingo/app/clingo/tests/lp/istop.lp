#include <incmode>.

#const istop="UNSAT".

#program base.

:- .
