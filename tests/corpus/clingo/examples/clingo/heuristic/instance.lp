vertex(1..4).
edge(1,2).
edge(2,3).
edge(3,4).
color(r).
color(g).
color(b).
