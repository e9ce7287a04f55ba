% Directives that do not change the answer sets, an external and a head-cycle-free
% disjunction.
#external rain. [free]
#external sun.
wet ; dry :- rain.
dry :- sun.
{ walk; drive } 1.
#minimize { 1,walk : walk; 2,drive : drive }.
#heuristic walk. [1,sign]
#project walk/0.
#program later.
late.
