% planning.lp -- the generic planning encoding of sous (seed 000, 3.2.2-3.3).
%
% It turns the functional units of the unit library (kb/units/main, kb/units/sub) into a plan:
% main units from the text, every missing sub-unit inserted where an input node does not match
% (Fig. 9 C-2), hand deadlocks resolved by releasing or handing over (Fig. 9 E-1), each unit on a
% hand.  Time is a sequence of steps with at most one unit a step (a step is not a time: the
% schedule in seconds is timing.lp's); the multi-shot driver adds steps until a plan exists.
%
% Expects (facts from the scene, the robot and the recipe reader):
%   object(O), isa(O,C)            O is an object of class C (and of every superclass of C)
%   place(P), place_type(P,PT)     P is a place of the table of type PT (storage, work_space, stove)
%   hand(H), hands(N)              the robot's hands and how many there are
%   init(F)                        fluent F holds before the first step
%   origin(O,X)                    object O stood at X in the scene, before any plan
%   instruction(I,M), text(I)      instruction I of the text asks for main motion M
%   implied_for(K,J)               implied instruction K (implied(M,...)) is part of text instruction J
%   mention(I,R,C)                 the text names an object of class C in role R of instruction I
%   mention_isa(I,R,C)             ... and that class is C or a subclass of C (what a unit may test;
%                                  for a pronoun too, of what it stands for)
%   mention_object(I,R,O)          ... by the name of object O ("the mixing bowl": mixing_bowl),
%                                  if the scene has an object so named
%   same_object(I,R,J,R2)          role R of I is the object of role R2 of J (a pronoun, "it")
%   param(I,K,V)                   parameter K of instruction I is V ("manner","half")
%   text_duration(I,S)             the text says how long instruction I takes: S seconds ("rest
%                                  for 10 minutes": 600)
%   object_role(R)                 R is a role for an ingredient (object, object2, ...)
%   place_cost(H,P,C), object_cost(H,O,C)  cost C of hand H working at place P / on object O (cm)
%   out_of_reach(H,X)              hand H cannot reach object X where the scene has it, or place X,
%                                  and another hand can (kb.scene.out_of_reach)
%   hint(A,T) (optional)           a known plan runs unit A at step T (a search heuristic only)
%   excluded(A) (optional)         unit A is left out of the search (the driver's improvement of a
%                                  known plan searches over that plan's units only)
% Expects (from the unit library):
%   default_needs(I,R,C), pre(I,F), effect(I,E), duration(I,D), support_hand(I), realised_as(I,M),
%   handless(I) (optional)         the unit takes no hand: it waits while the food does the work
%   unfit(I,R,O) (optional)        object O of a class role R needs cannot fill it (the scene
%                                  as it is at first says so: a cup that holds oil is no bowl to mix in),
%   establishes(M,E)               a unit of motion M may be inserted wherever a unit needs E
%   instrument(I,R) (optional)     role R of I is only a means (a tool, the board): sharing its
%                                  object does not keep two instructions in the text's order
%   and, for sub-motions, action/1, motion/2, acting/2, support/2, pre/2, add/2, del/2, uses/2,
%   duration/2 and prepares/2 (the unit only brings an object into position) directly.
% Defines:
%   brought_after(I,O), vessel_of(I,V)  what a later instruction brings, and the objects of the
%                                  handless instruction I it must not go into before I is done
%   after(I,J)                     instruction J (of the text, or implied by a later one) must
%                                  follow text instruction I: they share an object
%   role(I,R,O)                    the object that fills role R of instruction I
%   ingredient_role(I,R), ingredient_count(I,N)   the ingredient roles of I, and how many
%   names_class(I,R,C), ingredient_kind(I,O), holds_other(I,C), holds_ingredient(I,R,C)
%                                  what the text names in a role (through pronouns), what may be
%                                  an ingredient, a container still holding something else the
%                                  scene put in it / holding an ingredient
%   action(A), acting(A,H), support(A,H), motion(A,M), main_of(A,I)
%   pre(A,F), add(A,F), del(A,F), uses(A,O), duration(A,D)
%   occ(A,T)                       unit A is the unit of step T
%   holds(F,T)                     fluent F holds after step T (T=0: initially)
% Fluents: at(O,X) (X a place, an object it lies on/in, or a hand), state(O,S), done(I),
%   and derived ones: free(H), and at_type(O,PT), accessible(O), loose(O) where a unit needs them
%   (wanted/1: deriving them for every object at every step costs grounding and tells nothing).

#const hands_free_at_end = 1.   % the robot ends with empty hands

#program base.

% --- implied main units (seed 000, 4.2: "heat oil in a frying pan" also pours the oil and
% turns the stove on) come in as facts instruction(implied(...),M) and given(I,R,O): the driver
% derives them from wanted_by_text/2 and establishes/2 in a first grounding (see solve.py),
% so that they are facts here and the roles below ground without recursion through negation.
wanted_by_text(I,F) :- pre(main(I,H,S),F), text(I).

% --- roles: which scene object fills each role of each instruction --------------------
needs(I,R,C) :- mention(I,R,C).
needs(I,R,C) :- default_needs(I,R,C), not mention(I,R,_).
role_of(I,R) :- needs(I,R,_).
role_of(I,R) :- same_object(I,R,_,_).
bound_elsewhere(I,R) :- same_object(I,R,_,_).
bound_elsewhere(I,R) :- given(I,R,_).
% the text names the object itself ("put it in the mixing bowl", FOON's labels): that one, not any
% object of its class, fills the role
given(I,R,O) :- mention_object(I,R,O), text(I), object(O).
cand(I,R,O) :- role_of(I,R), not bound_elsewhere(I,R), object(O), isa(O,C) : needs(I,R,C); not unfit(I,R,O).
ncand(I,R,N) :- role_of(I,R), not bound_elsewhere(I,R), N = #count{ O : cand(I,R,O) }.
role(I,R,O) :- cand(I,R,O), ncand(I,R,1).
{ role(I,R,O) : cand(I,R,O) } 1 :- ncand(I,R,N), N > 1.
% a chosen role is part of every model: the steps alone do not say which object a unit worked on
#show role(I,R,O) : role(I,R,O), ncand(I,R,N), N > 1.
role(I,R,O) :- same_object(I,R,J,R2), role(J,R2,O).
role(I,R,O) :- given(I,R,O), isa(O,C) : needs(I,R,C).
filled(I,R) :- role(I,R,_).
% the ingredients of an instruction: its object roles (object, object2, ...) that are filled
ingredient_role(I,R) :- role_of(I,R), object_role(R).
% how many there are (a unit that works on each in turn takes its time for each)
ingredient_count(I,N) :- instruction(I,_), N = #count{ R : ingredient_role(I,R) }.
% what the text says of them, for units to test: the class named in a role, through pronouns
% ("mix it with the cucumber"); the objects of those classes; the containers that still hold what
% the scene put in them and is none of them (the cup of oil, for whisking an egg); and those that
% hold one of them
names_class(I,R,C) :- mention(I,R,C).
names_class(I,R,C) :- same_object(I,R,J,R2), names_class(J,R2,C).
ingredient_kind(I,O) :- names_class(I,R,C), object_role(R), isa(O,C).
holds_other(I,C) :- text(I), origin(O,C), init(at(O,C)), object(C), not ingredient_kind(I,O).
holds_ingredient(I,R,C) :- names_class(I,R,K), object_role(R), init(at(O,C)), object(C), isa(O,K).
% an unfilled role is refuted under the assumption check(filled(I,R)): the core explains it
#external check(filled(I,R)) : role_of(I,R), text(I).
:- role_of(I,R), text(I), not filled(I,R), check(filled(I,R)).
% two roles of one instruction are two different objects (an ingredient named twice is one); a text
% that names one object for two
% roles is refuted under the assumption check(distinct(I)), so the core can say so
role_clash(I,R1,R2,O) :- role(I,R1,O), role(I,R2,O), R1 < R2, not object_role(R1).
role_clash(I,R1,R2,O) :- role(I,R1,O), role(I,R2,O), R1 < R2, not object_role(R2).
#external check(distinct(I)) : text(I).
:- role_clash(I,_,_,_), text(I), check(distinct(I)).
unfilled(I) :- role_clash(I,_,_,_), not text(I).  % an implied unit that would clash is not used

% --- main units: one action per instruction and acting hand ----------------------------
main_motion_of(I,M) :- instruction(I,M), not realised_as(I,_).
main_motion_of(I,M) :- realised_as(I,M).
% a unit that gives an instruction no duration does not do it ("serve" with no dish named)
timed(I) :- instruction(I,_), duration(I,_).
action(main(I,H,S)) :- timed(I), hand(H), hand(S), H != S, support_hand(I), hands(2), not handless(I).
action(main(I,H,none)) :- timed(I), hand(H), not support_hand(I), not handless(I).
action(main(I,H,none)) :- timed(I), hand(H), support_hand(I), hands(1), not handless(I).
% a unit that takes no hand (what the food does by itself: it cools, rests, soaks) keeps only its
% objects busy; the hands work on meanwhile (timing.lp orders units through what they share)
action(main(I,none,none)) :- timed(I), handless(I).
main_of(main(I,H,S),I) :- action(main(I,H,S)).
motion(main(I,H,S),M) :- action(main(I,H,S)), main_motion_of(I,M).
acting(main(I,H,S),H) :- action(main(I,H,S)), H != none.
support(main(I,H,S),S) :- action(main(I,H,S)), S != none.
duration(main(I,H,S),D) :- action(main(I,H,S)), duration(I,D).

% unit preconditions in role terms become fluents over the bound objects
pre(main(I,H,S), at(O1,O2))          :- action(main(I,H,S)), pre(I,on(R1,R2)), role(I,R1,O1), role(I,R2,O2).
pre(main(I,H,S), at_type(O,PT))      :- action(main(I,H,S)), pre(I,at_type(R,PT)), role(I,R,O).
pre(main(I,H,S), at(O,H))            :- action(main(I,H,S)), pre(I,held(R)), role(I,R,O).
pre(main(I,H,S), state(O,St))        :- action(main(I,H,S)), pre(I,state(R,St)), role(I,R,O).
pre(main(I,H,S), accessible(O))      :- action(main(I,H,S)), pre(I,accessible(R)), role(I,R,O).
pre(main(I,H,S), loose(O))           :- action(main(I,H,S)), pre(I,loose(R)), role(I,R,O).
pre(main(I,H,S), free(H))            :- action(main(I,H,S)), pre(I,free_hand).
pre(main(I,H,S), free(S))            :- action(main(I,H,S)), S != none.
add(main(I,H,S), at(O1,O2))          :- action(main(I,H,S)), effect(I,on(R1,R2)), role(I,R1,O1), role(I,R2,O2).
add(main(I,H,S), state(O,St))        :- action(main(I,H,S)), effect(I,state(R,St)), role(I,R,O).
del(main(I,H,S), state(O,St))        :- action(main(I,H,S)), effect(I,unstate(R,St)), role(I,R,O).
uses(main(I,H,S), O)                 :- action(main(I,H,S)), role(I,_,O).
% a main unit needs every one of its roles filled
unfilled(I) :- role_of(I,R), not filled(I,R).

% --- relevance: the fluents some unit needs, so sub-units are generated only for them --
wanted(F) :- pre(A,F), action(A).

% a text instruction that cannot be done is refuted under the assumption check(done(I))
#external check(done(I)) : text(I).

% the order of the text binds only between instructions that share an object (DESIGN.md), unless
% the object is only a means to both: the knife of two cuts, the board two foods are peeled on
% (instrument/2, declared by the units); a unit implied by instruction J is part of J ("heat the pan,
% then put the onion and the oil in it" pours the oil after the heat)
after(I,J) :- text(I), text(J), I < J, role(I,R,O), role(J,_,O), not instrument(I,R).
after(I,J) :- text(I), text(J), I < J, role(I,_,O), role(J,R,O), not instrument(J,R).
after(I,K) :- implied_for(K,J), text(I), I < J, role(I,R,O), role(K,_,O), not instrument(I,R).
after(I,K) :- implied_for(K,J), text(I), I < J, role(I,_,O), role(K,R,O), not instrument(K,R).

% --- what a handless instruction works on: the stove heats the oil in the pan for the text's two
% minutes by itself; what a later instruction of the text brings (the pork to fry) goes into the pan
% after that, not with the oil.  A sub-unit does not put it into an object of such an instruction
% until the instruction is done (a hand that works meanwhile is the point of handless units)
brought_after(I,O) :- handless(I), text(I), text(J), I < J, role(J,_,O), not role(I,_,O).
vessel_of(I,V) :- handless(I), text(I), role(I,_,V), brought_after(I,_).

% --- reach: a hand does not put an object where its arm cannot reach (seed 000, Fig. 13) ---
% back at its home: the object's own position in the scene; elsewhere on a place: its centre
unreachable(A) :- acting(A,H), add(A,at(O,X)), origin(O,X), place(X), out_of_reach(H,O).
unreachable(A) :- acting(A,H), add(A,at(O,P)), place(P), not origin(O,P), out_of_reach(H,P).
% a hand-over to a hand that could not have taken the object where the scene has it is no
% detour (the dominance rule of step/1 lets it follow the grasp)
relay(hand_over(O,H1,H2)) :- action(hand_over(O,H1,H2)), out_of_reach(H2,O).

% --- generic bookkeeping --------------------------------------------------------------
motion_kind(M, main) :- main_motion(M).
uses(A,H) :- acting(A,H).
uses(A,H) :- support(A,H).
mover(O) :- add(_, at(O,_)).

% --- the plan's atoms, shown only when the driver reads the whole plan (show_plan true) -----
#external show_plan.
#show role(I,R,O) : role(I,R,O), show_plan.
% what a unit is made of, for the units of the plan (the driver picks them; the others are not read)
#external picked(A) : action(A).
#show action(A) : picked(A).
#show motion(A,M) : motion(A,M), picked(A).
#show acting(A,H) : acting(A,H), picked(A).
#show support(A,H) : support(A,H), picked(A).
#show uses(A,O) : uses(A,O), picked(A).
#show main_of(A,I) : main_of(A,I), picked(A).
#show duration(A,D) : duration(A,D), picked(A).
#show pre(A,F) : pre(A,F), picked(A).
#show add(A,F) : add(A,F), picked(A).
#show del(A,F) : del(A,F), picked(A).

#program derive(t).
#show holds(F,t) : holds(F,t), show_plan.
% derived fluents after step t (at_type, accessible and loose only where some unit needs them)
loc(O,X,t) :- holds(at(O,X),t).
loc(O,P,t) :- holds(at(O,C),t), loc(C,P,t), object(C).
holding(H,t) :- holds(at(_,H),t), hand(H).
holds(free(H),t) :- hand(H), not holding(H,t).
holds(at_type(O,PT),t) :- wanted(at_type(O,PT)), loc(O,P,t), place_type(P,PT).
in_storage(O,t) :- loc(O,P,t), place_type(P,storage).
holds(accessible(O),t) :- wanted(accessible(O)), not in_storage(O,t).
held_obj(O,t) :- holds(at(O,H),t), hand(H).
holds(loose(O),t) :- wanted(loose(O)), not held_obj(O,t).
at_home(O,t) :- origin(O,X), holds(at(O,X),t).
% where the scene has it: at home, and so is what it lies on or in (the butter on its plate)
at_scene_pose(O,t) :- at_home(O,t), origin(O,P), place(P).
at_scene_pose(O,t) :- at_home(O,t), origin(O,C), object(C), at_scene_pose(C,t).
inside(O2,O,t) :- holds(at(O2,O),t), object(O).
inside(O3,O,t) :- holds(at(O3,O2),t), inside(O2,O,t), object(O2).

#program initial.
holds(F,0) :- init(F).

#program landmarks.
% --- the least number of units worth trying (seed 000, Fig. 9 C-2: an input node that the
% configuration does not match needs an inserted sub-unit).  An object that every variant of a
% text unit needs elsewhere than it is at first -- somewhere no text unit puts it -- is moved
% there by a unit the text does not ask for (a sub-unit or an implied main unit); objects that no
% single unit moves together are moved by different units.  The driver tries no plan of fewer
% units than the text's instructions and these (least_sub_units/1; while roles are open, the
% least of its values is the bound).
% Why no plan has fewer: at/2 changes only through add/2 (inertia, step(t)), so a position that
% does not hold at first is made by a unit that adds it; a derived position of an anchored object
% changes only when that object itself moves; every text instruction runs once, in one of its
% variants; and a counted object is moved by no unit together with another object.
% An object's position fluents: where it is (direct), and -- while it lies on a place or in a
% hand, not in or on another object that could carry it -- what is derived from where it is.
lm_anchored(O) :- init(at(O,P)), place(P), not object(P).
lm_anchored(O) :- init(at(O,H)), hand(H).
lm_position(at(O,X),O,direct) :- wanted(at(O,X)).
lm_position(at_type(O,PT),O,derived) :- wanted(at_type(O,PT)), lm_anchored(O).
lm_position(accessible(O),O,derived) :- wanted(accessible(O)), lm_anchored(O).
lm_position(loose(O),O,derived) :- wanted(loose(O)), lm_anchored(O).
lm_by_text(F) :- lm_position(F,_,direct), main_of(A,I), text(I), add(A,F).
lm_by_text(F) :- lm_position(F,O,derived), main_of(A,I), text(I), add(A,at(O,_)).
lm_blocked(A,O) :- main_of(A,I), text(I), pre(A,F), lm_position(F,O,_), not holds(F,0), not lm_by_text(F).
lm_must_move(O) :- text(I), object(O), main_of(_,I), lm_blocked(A,O) : main_of(A,I).
lm_moved_with(O) :- lm_must_move(O), add(A,at(O,_)), add(A,at(O2,_)), O2 != O.
least_sub_units(N) :- N = #count{ O : lm_must_move(O), not lm_moved_with(O) }.

#program step(t).
% guess: at most one unit a step; once a step is empty, so are all later ones
{ occ(A,t) : action(A), not unreachable(A), not excluded(A) } 1.
busy(t) :- occ(_,t).
% a plan found before (hint/2, from the stage-by-stage construction) guides the search when the
% solver runs with --heuristic=Domain
#heuristic occ(A,t) : hint(A,t). [10,true]
:- busy(t), t > 1, not busy(t-1).

% check: every input node of the unit matches the configuration before it
:- occ(A,t), pre(A,F), not holds(F,t-1).
% nor puts what a later instruction brings into the vessel of a handless one still to come
:- occ(A,t), not main_of(A,_), add(A,at(O,V)), vessel_of(I,V), brought_after(I,O), not holds(done(I),t-1).
% nor takes an object from where the scene has it beyond its arm's reach (a pour into a far bowl
% only reaches over it, with the source in the hand)
:- occ(A,t), acting(A,H), add(A,at(O,_)), at_scene_pose(O,t-1), out_of_reach(H,O).
% a main unit runs once; units sharing an object keep the text's order (DESIGN.md)
:- occ(A,t), main_of(A,I), holds(done(I),t-1).
:- occ(A,t), main_of(A,I), unfilled(I).
:- occ(A,t), main_of(A,J), after(I,J), not holds(done(I),t-1).

% state transition: effects, then inertia
holds(at(O,X),t) :- occ(A,t), add(A,at(O,X)).
moved(O,t) :- occ(A,t), add(A,at(O,_)).
holds(at(O,X),t) :- holds(at(O,X),t-1), not moved(O,t).
holds(state(O,S),t) :- occ(A,t), add(A,state(O,S)).
unset(O,S,t) :- occ(A,t), del(A,state(O,S)).
holds(state(O,S),t) :- holds(state(O,S),t-1), not unset(O,S,t).
holds(done(I),t) :- occ(A,t), main_of(A,I).
holds(done(I),t) :- holds(done(I),t-1).

% dominance: a unit that only brings an object into position (prepares/2) is pointless when the
% object was brought into position by the previous such unit and nothing used it since (but for
% a relay/1 between hands)
holds(prepared(O),t) :- occ(A,t), prepares(A,O).
holds(prepared(O),t) :- holds(prepared(O),t-1), not touched(O,t).
touched(O,t) :- occ(A,t), uses(A,O), not prepares(A,O).
touched(O,t) :- occ(A,t), prepares(A,O).
:- occ(A,t), prepares(A,O), holds(prepared(O),t-1), not relay(A).

% what a step touches: its objects, its hands, and whatever lies on or in what it moves
used(R,t) :- occ(A,t), uses(A,R).
used(O2,t) :- occ(A,t), add(A,at(O,_)), inside(O2,O,t-1).

#program cost(t).
% optimise (below the makespan, which the driver bounds): fewest units, then the hand nearer
% to what it works on (seed 000, 3.3, Fig. 13).  Only an optimising solve reads these; the driver
% grounds them for every step just before one (a third of a step's grounding, often never needed)
:~ occ(A,t). [1@2,t]
:~ occ(A,t), acting(A,H), uses(A,O), at_home(O,t-1), object_cost(H,O,C). [C@1,t,O]
:~ occ(A,t), acting(A,H), uses(A,O), object(O), not at_home(O,t-1), loc(O,P,t-1), place_cost(H,P,C). [C@1,t,O]

#program check(t).
#external query(t).
:- query(t), text(I), not holds(done(I),t), check(done(I)).
:- query(t), hands_free_at_end = 1, holding(H,t), hand(H).
% nor with a hand holding what it cannot put back (the other hand could)
:- query(t), holds(at(O,H),t), hand(H), out_of_reach(H,O).
