node(a;b;c;d).
edge(a,b;b,(a;c;d);c,(a;d);d,(a;c)).
