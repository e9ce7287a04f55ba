% Planning with a skeleton plan: the action terms to consider (replaces candidates.lp).
% Only kinds of action that change the state are considered between the skeleton's
% items, one per group of kinds with the same preconditions and effects in step.lp:
%   walk (run is the same), drop (release), wash (rinse, scrub; wipe needs more),
%   putback / putin (putobjback puts back to the grab's origin, which they reach too).
% An action without effects (lookat, watch, touch, push, ...) never enables another,
% so a shortest plan contains one only where the skeleton names it; the planner adds
% the skeleton's own action terms as facts candidate(A). See docs/planner.md.
#program base.
candidate(walk(X)) :- node(X). candidate(find(X)) :- node(X). candidate(grab(X)) :- node(X).
candidate(open(X)) :- node(X). candidate(close(X)) :- node(X).
candidate(switchon(X)) :- node(X). candidate(switchoff(X)) :- node(X).
candidate(plugin(X)) :- node(X). candidate(plugout(X)) :- node(X).
candidate(sit(X)) :- node(X). candidate(lie(X)) :- node(X). candidate(standup).
candidate(turnto(X)) :- node(X). candidate(puton(X)) :- node(X). candidate(drop(X)) :- node(X).
candidate(wash(X)) :- node(X).
candidate(putback(O,D)) :- holdable(O), object(D).
candidate(putin(O,D)) :- holdable(O), object(D).
candidate(pour(O,D)) :- holdable(O), object(D).
