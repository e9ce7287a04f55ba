#const x = 42.
#const y = f(x,z).
p(x,y).
