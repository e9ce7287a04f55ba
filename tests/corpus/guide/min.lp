% Optimize
#minimize { C,X,Y : cycle(X,Y), cost(X,Y,C) }.
