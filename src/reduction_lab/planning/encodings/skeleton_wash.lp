% The CLMASP paper's Listing "ASP Encoding for wash and find", as printed, with the
% skeleton plan P = find(2); wash(2) (lines 23-25, 28). `#include <incmode>` and
% `#const tmax` are left to the multi-shot loop (planner/incremental.py), which
% grounds base, step(t) and check(t) and sets the external query(t) like incmode.
#program base.
num(0..30). time(0).
is(1,character). is(2,clothesshirt).
robot(1). object(2).
action_of(wash(O)) :- object(O).
action_of(find(O)) :- object(O).
h(hand_empty(1),0). h(same_loc(1,2),0).
task(wash(O)) :- is(O,clothesshirt), object(O).
#program step(t).
time(T) :- num(T), T==t.
1{occurs(A,t):action_of(A)}1.
h(clean(O),t) :- occurs(wash(O),t), object(O).
:- occurs(wash(O),t), not h(hand_empty(C),t-1), robot(C), object(O).
:- occurs(wash(O),t), not h(found(O),t-1), object(O).
h(found(O),t) :- occurs(find(O),t), object(O).
:- occurs(find(O),t), not h(same_loc(C,O),t-1), robot(C), object(O).
h(hand_empty(C),t) :- h(hand_empty(C),t-1), not -h(hand_empty(C),t),robot(C).
h(same_loc(C,O),t) :- h(same_loc(C,O),t-1), not -h(same_loc(C,O),t), robot(C), object(O).
h(clean(O),t) :- h(clean(O),t-1), not -h(clean(O),t), object(O).
% goal(wash(O),t):-h(clean(O),t),object(O).
goal(subtask(p,find(2),1),t) :- occurs(find(2),t).
goal(subtask(p,wash(2),2),t) :- occurs(wash(2),t).
goal(p,t) :- goal(subtask(p,find(2),1),T1), time(T1), goal(subtask(p,wash(2),2),T2), time(T2), T1<=T2, T2<=t.
#program check(t).
#external query(t).
% :-query(t),not goal(Task,t),task(Task).
:-query(t),not goal(p,t).
#show occurs/2.
