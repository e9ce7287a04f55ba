% The paper's program Π′ (Section "Reduce Domains of Variables"):
% with D = {a}, Π′|_D has an answer set but Π′ has none,
% so {a} is neither an admissible nor a safe reduction; {a, b} is both.
f(a). f(b). g(a,b).
:- g(X,Y), f(X), f(Y).
