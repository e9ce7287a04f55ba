a.
#program a(s,t).
b(s,t).
#program base.
c.
