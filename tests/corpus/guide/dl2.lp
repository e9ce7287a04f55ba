{a}.
&diff {x-y} <= -4.
&diff {x-y} <= -3 :- a. 
