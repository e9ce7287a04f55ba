% Planning: every action term over the nodes given as facts (after a domain
% restriction, over the reduced object set D* only); domain.lp keeps those whose
% static preconditions hold.
#program base.
candidate(walk(X)) :- node(X). candidate(run(X)) :- node(X). candidate(find(X)) :- node(X).
candidate(sit(X)) :- node(X). candidate(lie(X)) :- node(X). candidate(grab(X)) :- node(X).
candidate(open(X)) :- node(X). candidate(close(X)) :- node(X). candidate(putobjback(X)) :- node(X).
candidate(switchon(X)) :- node(X). candidate(switchoff(X)) :- node(X). candidate(drink(X)) :- node(X).
candidate(lookat(X)) :- node(X). candidate(pointat(X)) :- node(X). candidate(turnto(X)) :- node(X).
candidate(watch(X)) :- node(X). candidate(wipe(X)) :- node(X). candidate(puton(X)) :- node(X).
candidate(greet(X)) :- node(X). candidate(drop(X)) :- node(X). candidate(release(X)) :- node(X).
candidate(read(X)) :- node(X). candidate(touch(X)) :- node(X). candidate(type(X)) :- node(X).
candidate(push(X)) :- node(X). candidate(pull(X)) :- node(X). candidate(move(X)) :- node(X).
candidate(wash(X)) :- node(X). candidate(rinse(X)) :- node(X). candidate(scrub(X)) :- node(X).
candidate(squeeze(X)) :- node(X). candidate(plugin(X)) :- node(X). candidate(plugout(X)) :- node(X).
candidate(cut(X)) :- node(X). candidate(eat(X)) :- node(X).
candidate(standup). candidate(sleep). candidate(wakeup).
candidate(putback(O,D)) :- holdable(O), object(D).
candidate(putin(O,D)) :- holdable(O), object(D).
candidate(pour(O,D)) :- holdable(O), object(D).
