&diff {x-y} <= -4.
a :- &diff {x-y} <= -3. 
