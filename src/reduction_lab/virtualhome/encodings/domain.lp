% VirtualHome world model, base part (Pi_domain of the CLMASP paper, Section
% "Encoding of Answer Set Planning"). Python supplies the environment graph as facts:
%   is(I,Class)  robot(C)  object(I)  room(I)  prop(I,P)  state(I,S)
%   relation(R,X,Y) with R in in, on, close, facing, between, holds_rh, holds_lh
%   knifelike(I)  (class name contains "knife", as VirtualHome's [Cut] checks)
% Restricting the object domain (the planner's D*) means giving these facts for a
% subset of the node ids only; nothing below names an object id.
#program base.

seated0(C) :- robot(C), state(C,sitting).
seated0(C) :- robot(C), state(C,lying).

node(X) :- object(X).
node(X) :- robot(X).

% Initial state s_0. Only what some considered action can change is a fluent h(F,0);
% the rest is the static s(F), so that the frame axioms range over the few fluents
% that can change. A relation can change only when it involves the character or an
% object it can grab (every effect on a relation involves the character or the object
% it grabs, carries or puts); an object's state can change only when some considered
% action sets it. When planning, every action is considered (candidates.lp).
mobile(X) :- robot(X).
mobile(O) :- action_of(grab(O)).
mobile(O) :- relation(holds_rh,_,O).
mobile(O) :- relation(holds_lh,_,O).
changeable(R,X,Y) :- relation(R,X,Y), mobile(X).
changeable(R,X,Y) :- relation(R,X,Y), mobile(Y).
h(in(X,Y),0)      :- relation(in,X,Y), changeable(in,X,Y).
h(on(X,Y),0)      :- relation(on,X,Y), changeable(on,X,Y).
h(close(X,Y),0)   :- relation(close,X,Y), changeable(close,X,Y).
h(facing(X,Y),0)  :- relation(facing,X,Y), changeable(facing,X,Y).
h(holds(C,rh,O),0) :- relation(holds_rh,C,O).
h(holds(C,lh,O),0) :- relation(holds_lh,C,O).
s(in(X,Y))     :- relation(in,X,Y), not changeable(in,X,Y).
s(on(X,Y))     :- relation(on,X,Y), not changeable(on,X,Y).
s(close(X,Y))  :- relation(close,X,Y), not changeable(close,X,Y).
s(facing(X,Y)) :- relation(facing,X,Y), not changeable(facing,X,Y).
settable(O,S) :- sets(A,O,S,_), action_of(A).
settable(O,S) :- sets(A,O,_,S), action_of(A).
settable(C,S) :- robot(C), state(C,S).
h(state(O,S),0) :- state(O,S), settable(O,S).
s(state(O,S))   :- state(O,S), not settable(O,S).

% Occupancy limits of VirtualHome's SitExecutor and LieExecutor (default 1).
max_sit(couch,4). max_sit(bed,4). max_sit(chair,1). max_sit(loveseat,2).
max_sit(sofa,4). max_sit(toilet,1). max_sit(pianobench,2). max_sit(bench,2).
max_lie(couch,2). max_lie(bathtub,2). max_lie(bed,3). max_lie(loveseat,2).
max_lie(sofa,2). max_lie(bench,1).
sit_limit(N,M) :- prop(N,sittable), is(N,K), max_sit(K,M).
sit_limit(N,1) :- prop(N,sittable), not sit_limit_known(N).
sit_limit_known(N) :- prop(N,sittable), is(N,K), max_sit(K,_).
lie_limit(N,M) :- prop(N,lieable), is(N,K), max_lie(K,M).
lie_limit(N,1) :- prop(N,lieable), not lie_limit_known(N).
lie_limit_known(N) :- prop(N,lieable), is(N,K), max_lie(K,_).

% Classes VirtualHome's [Squeeze] accepts besides clothes.
squeezable_class(cleaning_solution). squeezable_class(tooth_paste).
squeezable_class(shampoo). squeezable_class(food_peanut_butter).
squeezable_class(dish_soap). squeezable_class(soap). squeezable_class(towel).
squeezable_class(rag). squeezable_class(paper). squeezable_class(sponge).
squeezable_class(food_lemon). squeezable_class(check).

% Objects the character can come to hold.
holdable(O) :- prop(O,grabbable), object(O).
holdable(O) :- is(O,water), object(O).
holdable(O) :- is(O,child), object(O).
holdable(O) :- relation(holds_rh,_,O).
holdable(O) :- relation(holds_lh,_,O).

% The actions and their static preconditions (object properties and classes).
% candidate(A) supplies the action terms to consider: candidates.lp enumerates all of
% them (for planning), replay.lp takes the script's.
% [PutOff], [LookAt_short] and [LookAt_long] are absent: VirtualHome's executor
% crashes on them (see docs/world-model.md), so no script containing them executes.
walk_like(walk(N),N) :- candidate(walk(N)), object(N).
walk_like(run(N),N)  :- candidate(run(N)), object(N).
action_of(A) :- walk_like(A,_).
action_of(find(O)) :- candidate(find(O)), object(O).
action_of(sit(O)) :- candidate(sit(O)), prop(O,sittable), object(O).
action_of(lie(O)) :- candidate(lie(O)), prop(O,lieable), object(O).
action_of(standup) :- candidate(standup).
action_of(sleep) :- candidate(sleep).
action_of(wakeup) :- candidate(wakeup).
action_of(grab(O)) :- candidate(grab(O)), holdable(O).
openable(O) :- prop(O,can_open), object(O).
openable(O) :- is(O,desk), object(O).
openable(O) :- is(O,window), object(O).
action_of(open(O)) :- candidate(open(O)), openable(O).
action_of(close(O)) :- candidate(close(O)), openable(O).
action_of(putback(O,D)) :- candidate(putback(O,D)), holdable(O), object(D).
action_of(putin(O,D)) :- candidate(putin(O,D)), holdable(O), object(D).
action_of(putobjback(O)) :- candidate(putobjback(O)), holdable(O).
action_of(switchon(O)) :- candidate(switchon(O)), prop(O,has_switch), object(O).
action_of(switchoff(O)) :- candidate(switchoff(O)), prop(O,has_switch), object(O).
action_of(drink(O)) :- candidate(drink(O)), prop(O,drinkable), holdable(O).
action_of(drink(O)) :- candidate(drink(O)), prop(O,recipient), holdable(O).
action_of(lookat(O)) :- candidate(lookat(O)), node(O).
action_of(pointat(O)) :- candidate(pointat(O)), node(O).
action_of(turnto(O)) :- candidate(turnto(O)), node(O).
action_of(watch(O)) :- candidate(watch(O)), prop(O,lookable), object(O).
action_of(wipe(O)) :- candidate(wipe(O)), object(O).
action_of(puton(O)) :- candidate(puton(O)), prop(O,clothes), holdable(O).
action_of(greet(O)) :- candidate(greet(O)), prop(O,person), node(O).
action_of(drop(O)) :- candidate(drop(O)), holdable(O).
action_of(release(O)) :- candidate(release(O)), holdable(O).
action_of(read(O)) :- candidate(read(O)), prop(O,readable), holdable(O).
action_of(touch(O)) :- candidate(touch(O)), object(O).
pour_source(O) :- prop(O,pourable), holdable(O).
pour_source(O) :- prop(O,drinkable), holdable(O).
pour_target(D) :- prop(D,recipient), object(D).
pour_target(D) :- is(D,hands_both), object(D).
pour_target(D) :- is(D,sponge), object(D).
pour_target(D) :- is(D,face), object(D).
action_of(pour(O,D)) :- candidate(pour(O,D)), pour_source(O), pour_target(D).
action_of(type(O)) :- candidate(type(O)), is(O,keyboard), object(O).
action_of(type(O)) :- candidate(type(O)), prop(O,has_switch), object(O).
action_of(push(O)) :- candidate(push(O)), object(O).
pullable(O) :- prop(O,movable), object(O).
pullable(O) :- is(O,button), object(O).
pullable(O) :- is(O,chair), object(O).
pullable(O) :- is(O,curtain), object(O).
action_of(pull(O)) :- candidate(pull(O)), pullable(O).
action_of(move(O)) :- candidate(move(O)), pullable(O).
action_of(wash(O)) :- candidate(wash(O)), object(O).
action_of(rinse(O)) :- candidate(rinse(O)), object(O).
action_of(scrub(O)) :- candidate(scrub(O)), object(O).
action_of(squeeze(O)) :- candidate(squeeze(O)), prop(O,clothes), object(O).
action_of(squeeze(O)) :- candidate(squeeze(O)), is(O,K), squeezable_class(K), object(O).
action_of(plugin(O)) :- candidate(plugin(O)), prop(O,has_plug), object(O).
action_of(plugout(O)) :- candidate(plugout(O)), prop(O,has_plug), object(O).
action_of(cut(O)) :- candidate(cut(O)), prop(O,eatable), prop(O,cuttable), object(O).
action_of(eat(O)) :- candidate(eat(O)), object(O).

% What each action needs and changes, by kind of precondition/effect (used in step.lp).
needs_close(grab(O),O) :- action_of(grab(O)).
needs_close(open(O),O) :- action_of(open(O)).
needs_close(close(O),O) :- action_of(close(O)).
needs_close(putback(O,D),D) :- action_of(putback(O,D)).
needs_close(putin(O,D),D) :- action_of(putin(O,D)).
needs_close(pour(O,D),D) :- action_of(pour(O,D)).
needs_close(switchon(O),O) :- action_of(switchon(O)).
needs_close(switchoff(O),O) :- action_of(switchoff(O)).
needs_close(sit(O),O) :- action_of(sit(O)).
needs_close(lie(O),O) :- action_of(lie(O)).
needs_close(wipe(O),O) :- action_of(wipe(O)).
needs_close(touch(O),O) :- action_of(touch(O)).
needs_close(type(O),O) :- action_of(type(O)).
needs_close(push(O),O) :- action_of(push(O)).
needs_close(pull(O),O) :- action_of(pull(O)).
needs_close(move(O),O) :- action_of(move(O)).
needs_close(wash(O),O) :- action_of(wash(O)).
needs_close(rinse(O),O) :- action_of(rinse(O)).
needs_close(scrub(O),O) :- action_of(scrub(O)).
needs_close(squeeze(O),O) :- action_of(squeeze(O)).
needs_close(plugin(O),O) :- action_of(plugin(O)).
needs_close(plugout(O),O) :- action_of(plugout(O)).
needs_close(cut(O),O) :- action_of(cut(O)).
needs_close(eat(O),O) :- action_of(eat(O)).
needs_hand(open(O)) :- action_of(open(O)).
needs_hand(grab(O)) :- action_of(grab(O)).
needs_hand(push(O)) :- action_of(push(O)).
needs_hand(pull(O)) :- action_of(pull(O)).
needs_hand(move(O)) :- action_of(move(O)).
needs_hand(squeeze(O)) :- action_of(squeeze(O)).
needs_hand(plugin(O)) :- action_of(plugin(O)).
needs_hand(plugout(O)) :- action_of(plugout(O)).
needs_hand(cut(O)) :- action_of(cut(O)).
needs_holding(putback(O,D),O) :- action_of(putback(O,D)).
needs_holding(putin(O,D),O) :- action_of(putin(O,D)).
needs_holding(pour(O,D),O) :- action_of(pour(O,D)).
needs_holding(drink(O),O) :- action_of(drink(O)).
needs_holding(puton(O),O) :- action_of(puton(O)).
needs_holding(drop(O),O) :- action_of(drop(O)).
needs_holding(release(O),O) :- action_of(release(O)).
needs_holding(read(O),O) :- action_of(read(O)).
needs_reachable(grab(O),O) :- action_of(grab(O)).
needs_reachable(touch(O),O) :- action_of(touch(O)).
needs_reachable(push(O),O) :- action_of(push(O)).
needs_reachable(pull(O),O) :- action_of(pull(O)).
needs_reachable(move(O),O) :- action_of(move(O)).
needs_state(open(O),O,closed) :- action_of(open(O)).
needs_state(close(O),O,open) :- action_of(close(O)).
needs_state(switchon(O),O,off) :- action_of(switchon(O)).
needs_state(switchoff(O),O,on) :- action_of(switchoff(O)).
needs_state(plugin(O),O,plugged_out) :- action_of(plugin(O)).
needs_state(plugout(O),O,plugged_in) :- action_of(plugout(O)).
needs_seated(standup). needs_seated(sleep). needs_seated(wakeup).
sets(open(O),O,open,closed) :- action_of(open(O)).
sets(close(O),O,closed,open) :- action_of(close(O)).
sets(switchon(O),O,on,off) :- action_of(switchon(O)).
sets(switchoff(O),O,off,on) :- action_of(switchoff(O)).
sets(plugin(O),O,plugged_in,plugged_out) :- action_of(plugin(O)).
sets(plugout(O),O,plugged_out,plugged_in) :- action_of(plugout(O)).
sets(wash(O),O,clean,dirty) :- action_of(wash(O)).
sets(rinse(O),O,clean,dirty) :- action_of(rinse(O)).
sets(scrub(O),O,clean,dirty) :- action_of(scrub(O)).
sets(wipe(O),O,clean,dirty) :- action_of(wipe(O)).
