% VirtualHome world model, step part (Pi_step of the CLMASP paper): preconditions,
% effects and frame axioms of the actions of VirtualHome's evolving-graph executor
% (virtualhome==2.3.0, simulation/evolving_graph/execution.py). occurs(A,t) is the
% action at step t; preconditions read the state at t-1, effects write the state at t.
% A failed precondition derives violated(A,t,Reason); enforce.lp turns these into
% constraints. docs/world-model.md lists every action with its rules.
#program step(t).

% ---- the state at t-1 as the executor's checks see it --------------------------
holding(C,O,t-1) :- h(holds(C,_,O),t-1).
busy(C,H,t-1) :- h(holds(C,H,_),t-1).
free_hand(C,rh,t-1) :- robot(C), not busy(C,rh,t-1).
free_hand(C,lh,t-1) :- robot(C), busy(C,rh,t-1), not busy(C,lh,t-1).
has_free_hand(C,t-1) :- free_hand(C,_,t-1).
% The executor reads the character's SITTING/LYING from the initial graph's node,
% never from the current state (EnvironmentState.get_char_node returns the graph's
% node), so every check of them sees the initial state; see domain.lp's seated0/1.
seated(C,t-1) :- seated0(C), t > 0.
holds_any(C,t-1) :- holding(C,_,t-1).

% INSIDE and ON at t-1, whether fluent or static (see domain.lp); CLOSE and FACING,
% which are many, are read from h/2 and s/1 by separate rules instead.
in_at(X,Y,t-1) :- h(in(X,Y),t-1).
in_at(X,Y,t-1) :- s(in(X,Y)).
on_at(X,Y,t-1) :- h(on(X,Y),t-1).
on_at(X,Y,t-1) :- s(on(X,Y)).

% _is_character_close_to: close to O, or close to Y with Y close to O or O on Y.
close_to(O,t-1) :- robot(C), h(close(C,O),t-1).
close_to(O,t-1) :- robot(C), h(close(C,Y),t-1), h(close(Y,O),t-1).
close_to(O,t-1) :- robot(C), h(close(C,Y),t-1), s(close(Y,O)).
close_to(O,t-1) :- robot(C), h(close(C,Y),t-1), on_at(O,Y,t-1).
% _is_character_face_to: the same with FACING.
face_to(O,t-1) :- robot(C), h(facing(C,O),t-1).
face_to(O,t-1) :- robot(C), h(facing(C,Y),t-1), h(facing(Y,O),t-1).
face_to(O,t-1) :- robot(C), h(facing(C,Y),t-1), s(facing(Y,O)).
% _is_inside: inside a closed thing that is not a room.
inside_closed(O,t-1) :- in_at(O,Y,t-1), h(state(Y,closed),t-1), not room(Y).
inside_closed(O,t-1) :- in_at(O,Y,t-1), s(state(Y,closed)), not room(Y).

% _get_room_node: a room is its own room; a node inside a room is in that room; a
% node inside exactly one non-room node is in that node's room.
multi_in(X,t-1) :- in_at(X,Y1,t-1), in_at(X,Y2,t-1), Y1 < Y2.
room_of(X,X,t-1) :- room(X).
room_of(X,R,t-1) :- in_at(X,R,t-1), room(R), not room(X).
room_of(X,R,t-1) :- in_at(X,Y,t-1), not room(Y), not room(X), not multi_in(X,t-1),
                    chain_room(Y,R,t-1).
chain_room(Y,R,t-1) :- in_at(Y,R,t-1), room(R).
chain_room(Y,R,t-1) :- in_at(Y,Z,t-1), not room(Z), not multi_in(Y,t-1),
                       chain_room(Z,R,t-1).
has_room(X,t-1) :- room_of(X,_,t-1).

% The executor's record of where a grabbed object came from (executor_data).
% With several equally first origins, all are recorded: the executor took the first
% in Python set order, which the model does not know.
recorded(O,t-1) :- h(grab_rec(O,_,_),t-1).
rec_ambiguous(O,t-1) :- h(grab_rec(O,X1,_),t-1), h(grab_rec(O,X2,_),t-1), X1 < X2.

% Uncertain closeness. maybe_close(X): the character may be CLOSE to X; maybe_oclose(O,X):
% O may be CLOSE to X. The model never counts them as close (a precondition needing
% them fails), and refuses to guess where the executor's behaviour depends on them.
maybe_near(N,t-1) :- h(maybe_close(N),t-1).
maybe_near(N,t-1) :- h(maybe_close(Y),t-1), h(close(Y,N),t-1).
maybe_near(N,t-1) :- h(maybe_close(Y),t-1), s(close(Y,N)).
maybe_near(N,t-1) :- h(maybe_close(Y),t-1), on_at(N,Y,t-1).
maybe_near(N,t-1) :- h(maybe_close(Y),t-1), h(maybe_oclose(Y,N),t-1).
maybe_near(N,t-1) :- robot(C), h(close(C,Y),t-1), h(maybe_oclose(Y,N),t-1).

% ---- preconditions --------------------------------------------------------------
violated(A,t,not_applicable) :- occurs(A,t), not action_of(A).

% [Walk] / [Run], and [Find] of something the character is not close to (which the
% executor runs as a walk).
find_only(N,t-1) :- occurs(find(N),t), robot(C), h(on(N,C),t-1).
find_only(N,t-1) :- occurs(find(N),t), prop(N,body_part).
find_only(N,t-1) :- occurs(find(N),t), close_to(N,t-1).
find_only(N,t-1) :- occurs(find(N),t), robot(C), seated(C,t-1).
walks(N,t) :- occurs(A,t), walk_like(A,N).
walks(N,t) :- occurs(find(N),t), not find_only(N,t-1), not maybe_near(N,t-1).
% When the character may be close to N, the executor either walks to N or only finds
% it: the model keeps what both do and marks the rest as uncertain (ufinds).
ufinds(N,t) :- occurs(find(N),t), not find_only(N,t-1), maybe_near(N,t-1).
finds(N,t) :- occurs(find(N),t), find_only(N,t-1).
violated(A,t,sitting_or_lying) :- occurs(A,t), walk_like(A,_), robot(C), seated(C,t-1).
violated(A,t,no_room) :- occurs(A,t), walk_like(A,N), not has_room(N,t-1).
violated(find(N),t,not_close) :- finds(N,t), not close_to(N,t-1).
violated(find(N),t,no_room) :- walks(N,t), occurs(find(N),t), not has_room(N,t-1).
violated(find(N),t,uncertain) :- ufinds(N,t), not has_room(N,t-1).
violated(find(N),t,uncertain) :- ufinds(N,t), robot(C), room_of(N,R,t-1),
                                 not room_of(C,R,t-1).
% (a walk would also move what the character carries into its current room)
violated(find(N),t,uncertain) :- ufinds(N,t), robot(C), holding(C,H,t-1),
                                 room_of(C,R,t-1), in_at(H,X,t-1), X != R.
violated(find(N),t,uncertain) :- ufinds(N,t), robot(C), holding(C,H,t-1),
                                 room_of(C,R,t-1), not in_at(H,R,t-1).

% Actions that need the character close to their (first or second) object.
violated(A,t,not_close) :- occurs(A,t), needs_close(A,O), not close_to(O,t-1).

% Actions that need a free hand.
violated(A,t,no_free_hand) :- occurs(A,t), needs_hand(A), robot(C), not has_free_hand(C,t-1).

% Actions that need the character to hold their first object.
violated(A,t,not_holding) :- occurs(A,t), needs_holding(A,O), robot(C),
                             not holding(C,O,t-1).

% Actions refused on objects inside a closed container.
violated(A,t,inside_closed) :- occurs(A,t), needs_reachable(A,O), inside_closed(O,t-1).

% Actions that need a state of their object.
violated(A,t,state_missing) :- occurs(A,t), needs_state(A,O,S), not h(state(O,S),t-1).
violated(open(O),t,still_on) :- occurs(open(O),t), h(state(O,on),t-1).
violated(open(O),t,still_on) :- occurs(open(O),t), s(state(O,on)).
violated(switchon(O),t,unplugged) :- occurs(switchon(O),t), h(state(O,plugged_out),t-1).
violated(switchon(O),t,unplugged) :- occurs(switchon(O),t), s(state(O,plugged_out)).

violated(grab(O),t,already_grabbed) :- occurs(grab(O),t), recorded(O,t-1).
violated(putin(O,D),t,not_open) :- occurs(putin(O,D),t), prop(D,can_open),
                                   not h(state(D,open),t-1), not s(state(D,open)).
violated(sit(O),t,sitting) :- occurs(sit(O),t), robot(C), state(C,sitting).
violated(sit(O),t,full) :- occurs(sit(O),t), sit_limit(O,M),
                           #count{ X : on_at(X,O,t-1) } >= M.
violated(lie(O),t,lying) :- occurs(lie(O),t), robot(C), state(C,lying).
violated(lie(O),t,full) :- occurs(lie(O),t), lie_limit(O,M),
                           #count{ X : on_at(X,O,t-1) } >= M.
violated(A,t,not_seated) :- occurs(A,t), needs_seated(A), robot(C), not seated(C,t-1).
violated(lookat(O),t,not_facing) :- occurs(lookat(O),t), not face_to(O,t-1).
violated(pointat(O),t,not_facing) :- occurs(pointat(O),t), not face_to(O,t-1).
violated(wipe(O),t,empty_hands) :- occurs(wipe(O),t), robot(C), not holds_any(C,t-1).
violated(cut(O),t,no_knife) :- occurs(cut(O),t), robot(C),
                               not holds_knife(C,t-1).
holds_knife(C,t-1) :- holding(C,K,t-1), knifelike(K).
violated(eat(O),t,not_eatable) :- occurs(eat(O),t), not prop(O,eatable),
                                  not eatable_on(O,t-1).
eatable_on(O,t-1) :- occurs(eat(O),t), on_at(X,O,t-1), prop(X,eatable).
% [Watch]: same room, facing it, and facing it directly when seated (not a computer).
violated(watch(O),t,no_room) :- occurs(watch(O),t), not has_room(O,t-1).
violated(watch(O),t,other_room) :- occurs(watch(O),t), has_room(O,t-1), robot(C),
                                   not same_room(O,C,t-1).
same_room(O,C,t-1) :- occurs(watch(O),t), robot(C), room_of(O,R,t-1), room_of(C,R,t-1).
violated(watch(O),t,not_facing) :- occurs(watch(O),t), not face_to(O,t-1).
violated(watch(O),t,not_facing) :- occurs(watch(O),t), not is(O,computer), robot(C),
                                   seated(C,t-1), not h(facing(C,O),t-1).
% [PutObjBack] needs the executor's record of the grab; when the model does not know
% where the object came from (several candidates), it refuses, to stay safe.
violated(putobjback(O),t,not_grabbed) :- occurs(putobjback(O),t), not recorded(O,t-1).
% With several recorded origins the model accepts only when the executor puts the
% object back to every one of them (CLOSE origins only) or to none of them.
violated(putobjback(O),t,uncertain) :- occurs(putobjback(O),t), rec_ambiguous(O,t-1),
                                       not back_to_all(O,t-1), not back_to_none(O,t-1).
back_to(O,X,t-1) :- occurs(putobjback(O),t), h(grab_rec(O,X,L),t-1), robot(C),
                    holding(C,O,t-1), close_to(X,t-1), puttable_into(X,L,t-1).
not_back_to(O,X,t-1) :- occurs(putobjback(O),t), h(grab_rec(O,X,_),t-1), robot(C),
                        not holding(C,O,t-1).
not_back_to(O,X,t-1) :- occurs(putobjback(O),t), h(grab_rec(O,X,_),t-1),
                        not close_to(X,t-1), not maybe_near(X,t-1).
not_back_to(O,X,t-1) :- occurs(putobjback(O),t), h(grab_rec(O,X,L),t-1),
                        not puttable_into(X,L,t-1).
back_to_all(O,t-1) :- occurs(putobjback(O),t), rec_ambiguous(O,t-1),
                      #count{ X : h(grab_rec(O,X,close),t-1), not back_to(O,X,t-1) } = 0,
                      #count{ X : h(grab_rec(O,X,L),t-1), L != close } = 0.
back_to_none(O,t-1) :- occurs(putobjback(O),t), rec_ambiguous(O,t-1),
                       #count{ X : h(grab_rec(O,X,_),t-1), not not_back_to(O,X,t-1) } = 0.

% ---- effects (add/del) ------------------------------------------------------------
% [Walk]: leave every CLOSE/FACING/INSIDE relation, enter the target's room, come
% close to the target, its containers, what it stands on, what is inside it (when it
% opens) and the body parts; carried objects follow into the room left behind.
del(in(C,X),t) :- walks(_,t), robot(C), h(in(C,X),t-1).
del(close(C,X),t) :- walks(_,t), robot(C), h(close(C,X),t-1).
del(close(X,C),t) :- walks(_,t), robot(C), h(close(X,C),t-1).
del(facing(C,X),t) :- walks(_,t), robot(C), h(facing(C,X),t-1).
del(facing(X,C),t) :- walks(_,t), robot(C), h(facing(X,C),t-1).
add(in(C,R),t) :- walks(N,t), robot(C), room_of(N,R,t-1).
near(N,t) :- walks(N,t), not room(N).
near(B,t) :- walks(N,t), not room(N), in_at(N,B,t-1), not room(B).
near(B,t) :- walks(N,t), not room(N), prop(B,body_part), object(B).
near(X,t) :- walks(N,t), prop(N,can_open), in_at(X,N,t-1).
near(S,t) :- walks(N,t), on_at(N,S,t-1).
walk_held(H,t) :- walks(_,t), robot(C), holding(C,H,t-1).
del(in(H,X),t) :- walk_held(H,t), h(in(H,X),t-1).
del(in(X,H),t) :- walk_held(H,t), h(in(X,H),t-1).
del(close(H,X),t) :- walk_held(H,t), h(close(H,X),t-1).
del(close(X,H),t) :- walk_held(H,t), h(close(X,H),t-1).
del(facing(H,X),t) :- walk_held(H,t), h(facing(H,X),t-1).
del(facing(X,H),t) :- walk_held(H,t), h(facing(X,H),t-1).
near(H,t) :- walk_held(H,t).
add(in(H,R),t) :- walk_held(H,t), robot(C), room_of(C,R,t-1).

% [Find] of something close: stop facing, come close to it.
del(facing(C,X),t) :- finds(_,t), robot(C), h(facing(C,X),t-1).
near(N,t) :- finds(N,t).

% CLOSE is symmetric for the character.
add(close(C,X),t) :- near(X,t), robot(C).
add(close(X,C),t) :- near(X,t), robot(C).

% [Sit] / [Lie] / [StandUp].
add(on(C,O),t) :- occurs(sit(O),t), robot(C).
add(facing(C,X),t) :- occurs(sit(O),t), robot(C), h(facing(O,X),t-1).
add(facing(C,X),t) :- occurs(sit(O),t), robot(C), s(facing(O,X)).
del(state(C,lying),t) :- occurs(sit(_),t), robot(C).
add(state(C,sitting),t) :- occurs(sit(_),t), robot(C).
add(on(C,O),t) :- occurs(lie(O),t), robot(C).
del(state(C,sitting),t) :- occurs(lie(_),t), robot(C).
add(state(C,lying),t) :- occurs(lie(_),t), robot(C).
del(state(C,sitting),t) :- occurs(standup,t), robot(C).
del(state(C,lying),t) :- occurs(standup,t), robot(C).

% [Grab]: the object leaves every ON/INSIDE/CLOSE/HOLDS relation (both ways), goes
% into a free hand (right first) and into the character's room; the character comes
% close to it and to the first non-room node it was on, else inside, else close to,
% which the executor records for [PutObjBack].
grabs(O,t) :- occurs(grab(O),t).
del(on(O,X),t) :- grabs(O,t), h(on(O,X),t-1).
del(on(X,O),t) :- grabs(O,t), h(on(X,O),t-1).
del(in(O,X),t) :- grabs(O,t), h(in(O,X),t-1).
del(in(X,O),t) :- grabs(O,t), h(in(X,O),t-1).
del(close(O,X),t) :- grabs(O,t), h(close(O,X),t-1).
del(close(X,O),t) :- grabs(O,t), h(close(X,O),t-1).
del(holds(X,H,O),t) :- grabs(O,t), h(holds(X,H,O),t-1).
near(O,t) :- grabs(O,t).
add(holds(C,H,O),t) :- grabs(O,t), free_hand(C,H,t-1).
add(in(O,R),t) :- grabs(O,t), robot(C), room_of(C,R,t-1).
origin(O,on,X,t-1) :- grabs(O,t), h(on(O,X),t-1), not room(X).
origin(O,in,X,t-1) :- grabs(O,t), h(in(O,X),t-1), not room(X), not origin_at(O,on,t-1).
origin(O,close,X,t-1) :- grabs(O,t), h(close(O,X),t-1), not room(X),
                         not origin_at(O,on,t-1), not origin_at(O,in,t-1).
origin_at(O,L,t-1) :- origin(O,L,_,t-1).
origin_ambiguous(O,t-1) :- origin(O,L,X1,t-1), origin(O,L,X2,t-1), X1 < X2.
near(X,t) :- grabs(O,t), origin(O,_,X,t-1), not origin_ambiguous(O,t-1).
add(grab_rec(O,X,L),t) :- grabs(O,t), origin(O,L,X,t-1).
% With several candidates the model does not know which one the character is now
% close to: it assumes none (a precondition needing it fails) and marks them all.
add(maybe_close(X),t) :- grabs(O,t), origin_ambiguous(O,t-1), origin(O,_,X,t-1).
del(maybe_close(X),t) :- walks(_,t), h(maybe_close(X),t-1).
del(maybe_close(X),t) :- grabs(X,t), h(maybe_close(X),t-1).
del(maybe_oclose(O,X),t) :- grabs(O,t), h(maybe_oclose(O,X),t-1).
del(maybe_oclose(X,O),t) :- grabs(O,t), h(maybe_oclose(X,O),t-1).
del(maybe_oclose(O,X),t) :- walk_held(O,t), h(maybe_oclose(O,X),t-1).
del(maybe_oclose(X,O),t) :- walk_held(O,t), h(maybe_oclose(X,O),t-1).

% [Find] that may be a walk (ufinds): close to N and no longer facing anything for
% sure; everything the character was close to, and everything a walk to N would make
% it close to, only maybe.
del(close(C,X),t) :- ufinds(_,t), robot(C), h(close(C,X),t-1).
del(close(X,C),t) :- ufinds(_,t), robot(C), h(close(X,C),t-1).
del(facing(C,X),t) :- ufinds(_,t), robot(C), h(facing(C,X),t-1).
near(N,t) :- ufinds(N,t).
add(maybe_close(X),t) :- ufinds(_,t), robot(C), h(close(C,X),t-1).
add(maybe_close(B),t) :- ufinds(N,t), not room(N), in_at(N,B,t-1), not room(B).
add(maybe_close(B),t) :- ufinds(N,t), not room(N), prop(B,body_part), object(B).
add(maybe_close(X),t) :- ufinds(N,t), prop(N,can_open), in_at(X,N,t-1).
add(maybe_close(S),t) :- ufinds(N,t), on_at(N,S,t-1).
% What the character carries stays close to it either way; a walk would drop the
% other CLOSE and the FACING edges of carried objects, a find would not: those become
% maybe. A walk would also take what is inside a carried object out of it (it drops
% INSIDE both ways); the model does not track INSIDE as maybe, so it refuses the step.
near(H,t) :- ufinds(_,t), robot(C), holding(C,H,t-1).
violated(find(N),t,uncertain) :- ufinds(N,t), robot(C), holding(C,H,t-1), in_at(_,H,t-1).
del(close(H,X),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(close(H,X),t-1), X != C.
del(close(X,H),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(close(X,H),t-1), X != C.
add(maybe_oclose(H,X),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(close(H,X),t-1), X != C.
add(maybe_oclose(X,H),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(close(X,H),t-1), X != C.
del(facing(H,X),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(facing(H,X),t-1).
del(facing(X,H),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(facing(X,H),t-1).
add(maybe_facing(H,X),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(facing(H,X),t-1).
add(maybe_facing(X,H),t) :- ufinds(_,t), robot(C), holding(C,H,t-1), h(facing(X,H),t-1).
del(maybe_facing(H,X),t) :- walk_held(H,t), h(maybe_facing(H,X),t-1).
del(maybe_facing(X,H),t) :- walk_held(H,t), h(maybe_facing(X,H),t-1).

% [PutBack] / [PutIn] / [PutObjBack]: out of the hand, onto/into the destination,
% both close to it; the grab record is cleared.
puts(O,D,on,t) :- occurs(putback(O,D),t).
puts(O,D,in,t) :- occurs(putin(O,D),t).
puts(O,D,L,t) :- occurs(putobjback(O),t), h(grab_rec(O,D,L),t-1), robot(C),
                 holding(C,O,t-1), close_to(D,t-1), puttable_into(D,L,t-1),
                 not rec_ambiguous(O,t-1).
% Put back to one of several CLOSE origins, all possible: out of the hand for sure,
% close to which one only maybe.
puts_some(O,t) :- occurs(putobjback(O),t), back_to_all(O,t-1).
del(holds(C,H,O),t) :- puts_some(O,t), h(holds(C,H,O),t-1).
add(maybe_close(X),t) :- puts_some(O,t), h(grab_rec(O,X,_),t-1).
add(maybe_oclose(O,X),t) :- puts_some(O,t), h(grab_rec(O,X,_),t-1).
add(maybe_oclose(X,O),t) :- puts_some(O,t), h(grab_rec(O,X,_),t-1).
clears_record(O,t) :- puts_some(O,t).
puttable_into(D,L,t-1) :- h(grab_rec(_,D,L),t-1), L != in.
puttable_into(D,in,t-1) :- h(grab_rec(_,D,in),t-1), not prop(D,can_open).
puttable_into(D,in,t-1) :- h(grab_rec(_,D,in),t-1), h(state(D,open),t-1).
puttable_into(D,in,t-1) :- h(grab_rec(_,D,in),t-1), s(state(D,open)).
del(holds(C,H,O),t) :- puts(O,_,_,t), h(holds(C,H,O),t-1).
near(D,t) :- puts(_,D,_,t).
add(close(O,D),t) :- puts(O,D,_,t).
add(close(D,O),t) :- puts(O,D,_,t).
add(on(O,D),t) :- puts(O,D,on,t).
add(in(O,D),t) :- puts(O,D,in,t).
clears_record(O,t) :- puts(O,_,_,t).

% [Drop] / [Release]: out of the hand, into the character's room.
drops(O,t) :- occurs(drop(O),t).
drops(O,t) :- occurs(release(O),t).
del(holds(C,H,O),t) :- drops(O,t), h(holds(C,H,O),t-1).
add(in(O,R),t) :- drops(O,t), robot(C), room_of(C,R,t-1).
clears_record(O,t) :- drops(O,t).
del(grab_rec(O,X,L),t) :- clears_record(O,t), h(grab_rec(O,X,L),t-1).

% [PutOn] (clothes): on the character, out of the hand.
add(on(O,C),t) :- occurs(puton(O),t), robot(C).
del(holds(C,H,O),t) :- occurs(puton(O),t), h(holds(C,H,O),t-1).

% [Pour]: the source goes inside the destination; water leaves the hand.
add(in(O,D),t) :- occurs(pour(O,D),t).
del(holds(C,H,O),t) :- occurs(pour(O,D),t), is(O,water), h(holds(C,H,O),t-1).

% [TurnTo]: face the object only.
del(facing(C,X),t) :- occurs(turnto(_),t), robot(C), h(facing(C,X),t-1).
add(facing(C,O),t) :- occurs(turnto(O),t), robot(C).

% Object states.
add(state(O,S),t) :- occurs(A,t), sets(A,O,S,_).
del(state(O,S),t) :- occurs(A,t), sets(A,O,_,S).

% ---- frame axioms (an added fluent wins over a deleted one, as in the executor,
% which applies each action's deletions before its additions) ----------------------
h(F,t) :- add(F,t).
-h(F,t) :- del(F,t), not add(F,t).
h(F,t) :- h(F,t-1), not -h(F,t).
