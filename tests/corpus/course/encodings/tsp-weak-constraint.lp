#include "tsp-core.lp".

:~ travel(X,Y), road(X,Y,D). [D,X,Y]
