{a}.
&sum{x; -1*y; 42*z:a} <= -3.
&dom{0..42} = x.
&dom{0..42} = y.
&dom{0..42} = z.
&maximize{y; 2*z}.
