num(3).
num(6).
div(N,@divisors(N)) :- num(N).
