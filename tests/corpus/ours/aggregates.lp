% Three tasks, two machines: each task on one machine, a machine's load bounded by
% #sum, a machine used iff #count of its tasks is positive; #show prints the plan.
task(1..3). machine(a;b). cost(1,2). cost(2,1). cost(3,2).
1 { on(T,M) : machine(M) } 1 :- task(T).
used(M) :- machine(M), #count { T : on(T,M) } >= 1.
:- machine(M), #sum { C,T : on(T,M), cost(T,C) } > 3.
both :- #count { M : used(M) } = 2.
#show on/2.
#show both/0.
