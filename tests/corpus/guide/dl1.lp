{a}.
&diff {x-y} <= -3 :- a. 
