#const y = 42.
#program base.
a.
