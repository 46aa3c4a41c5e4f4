% Generic engine of rule-based tree manipulation (seed 002, IV.C).
%
% A rule is a 5-tuple (N, P, I, C, A): name, activation patterns, ingress nodes, condition and a
% tree-manipulation action that adds or removes nodes relative to the ingress.  Rules live in
% kb/program_rules/*.lp (one rule a file); this file turns their output into "the tree after all
% rules", so that a rule's pattern also matches nodes other rules added.  "All potentially
% applicable rules must be applied": the unique answer set of this stratified program is the
% fixpoint of applying every rule, in the dependency order the rules declare.
%
% Stratification: rules see each other's output only positively (tnode, tkind, tparent, ...);
% `not` in a rule may only apply to predicates of the preliminary program or the target below.
%
% Expected (facts of the preliminary program P^; derived below from the compact facts that
% reasoner/program_compile.py writes):
%   node(N)            N is a node;  root(N): the program's root;  mo_root(N): the macro operator's root
%   leaf(N), inner(N)  N is a leaf (holds an action) / an inner node (holds seats)
%   parent(N, P)       N is a candidate of a seat of P
%   kind(N, K)         N maps a macro-operator node of kind K (task, segment, pick, grasp, ...)
%   command(N, C)      leaf N's command (move_arm, close_hand, ...)
%   mo(N)              N was mapped from the macro operator
%   has_pre(N)         N has a non-nil precondition
%   param(N, Key, V)   a parameter of N's action (V a string), for the keys the loaded rules read
%   manipulator_of(N, M)  the robot hand (manipulator) leaf N acts with
%   uses(N, R)         leaf N uses component R;  length_mm(N, L): path length of an arm move
% Target facts (kb/targets/<robot>.yaml):
%   manipulator(M, Arm, Hand); exclusive(R): component R must be allocated; mobile
%   command_uses(C, R)  command C uses component R ("$arm" / "$hand": the node's manipulator's)
%   setting(Key, V)     a setting of the target's rule set (speech_for, display_for, min_move_mm)
% Defined by rule files (the actions):
%   rule(R, Class)                 R is a rule, Class mandatory or convenience
%   depends_on(R, R2)              R reads R2's output: R2 applies first
%   activated(R, I)                R's pattern matched with ingress I
%   uses_output(R, N)              R's condition read node N (besides its ingress)
%   insert(R, New, Where, I, Rank) R adds node New: Where is before / after I (I's seat), first /
%                                  last (a seat of inner node I), alternative (a further candidate
%                                  of I's seat), under (a seat of the new inner node I, at Rank)
%   new_command(New, C), new_inner(New), new_kind(New, K), new_param(New, Key, V),
%   new_manipulator(New, M), new_pre(New, Pred, Args), new_guard(New, N) (precondition: the
%   inverse of N's), new_text(New, Prefix, N) (text: Prefix and N's name), new_topic(New, N)
%   (the node New comments), new_reads(New, Slot, Var), new_writes(New, Slot, Var)
%   remove(R, N)                   R removes node N (removal rules read the preliminary program only)
% Defines (shown): the actions above (new_inner/1 not shown: an added node without a command is
% inner), undeclared(R, R2), cyclic(R); origin(New, R) (not shown: insert/5 holds it).
% Also defined here (not shown): the t-predicates below (the tree after every rule), and
%   beside_ingress(W), inside_ingress(W): the insert positions W in the ingress's seat / in the ingress.

% --- the preliminary program from its compact facts ---------------------------------------------
% reasoner/program_compile.py writes one fact a node (i/4, l/4, iu/2, has_pre/1 and param/3 are handed
% over as clingo terms, not parsed as text: see _NodeFacts):
%   i(N, P, K, O)               inner node N, a candidate of a seat of P, of kind K (0: none); O is 1
%                               when N was mapped from the macro operator, else 0
%   l(N, P, T, O)               leaf N under P, of leaf type T, O as for i/4
%   lt(T, K, C, M, L, R)        leaves of type T have kind K, command C, manipulator M (0: none), path
%                               length L in mm of an arm move (-1: none) and use component R (0: none;
%                               a type using several components has one fact for each)
%   iu(N, R)                    inner node N uses component R
% besides root/1, node/1, inner/1 (the root), mo_root/1, has_pre/1, param/3 and the target.
% Where a predicate above only feeds a t-predicate below, the t-predicate reads the compact facts
% itself, and reasoner/program_compile.py grounds only the rules of this file whose predicates are
% read (by the rule files, by the rules kept, or shown): an unread predicate costs no atoms.
node(N) :- i(N, _, _, _).
node(N) :- l(N, _, _, _).
parent(N, P) :- i(N, P, _, _).
parent(N, P) :- l(N, P, _, _).
inner(N) :- i(N, _, _, _).
leaf(N) :- l(N, _, _, _).
kind(N, K) :- i(N, _, K, _), K != 0.
kind(N, K) :- l(N, _, T, _), lt(T, K, _, _, _, _), K != 0.
command(N, C) :- l(N, _, T, _), lt(T, _, C, _, _, _).
manipulator_of(N, M) :- l(N, _, T, _), lt(T, _, _, M, _, _), M != 0.
length_mm(N, L) :- l(N, _, T, _), lt(T, _, move_arm, _, L, _), L >= 0.
uses(N, R) :- l(N, _, T, _), lt(T, _, _, _, _, R), R != 0.
uses(N, R) :- iu(N, R).
mo(N) :- i(N, _, _, 1).
mo(N) :- l(N, _, _, 1).

% --- the tree after every rule ------------------------------------------------------------------
removed(N) :- remove(_, N).
tnode(N) :- node(N), not removed(N).
tnode(N) :- insert(_, N, _, _, _).
origin(N, R) :- insert(R, N, _, _, _).
% (the t-predicates below read the compact facts and test "not removed(N)" themselves rather than
% reading tnode/1, kind/2, parent/2: no atom of those is made unless a rule file reads it)

tleaf(N) :- l(N, _, _, _), not removed(N).
tleaf(N) :- new_command(N, _).
tinner(N) :- inner(N), not removed(N).
tinner(N) :- new_inner(N).
tkind(N, K) :- i(N, _, K, _), K != 0, not removed(N).
tkind(N, K) :- l(N, _, T, _), lt(T, K, _, _, _, _), K != 0, not removed(N).
tkind(N, K) :- new_kind(N, K).
tcommand(N, C) :- command(N, C), not removed(N).
tcommand(N, C) :- new_command(N, C).
tparam(N, K, V) :- param(N, K, V), not removed(N).
tparam(N, K, V) :- new_param(N, K, V).
tmanipulator(N, M) :- l(N, _, T, _), lt(T, _, _, M, _, _), M != 0, not removed(N).
tmanipulator(N, M) :- new_manipulator(N, M).
tmo(N) :- i(N, _, _, 1), not removed(N).
tmo(N) :- l(N, _, _, 1), not removed(N).
tpre(N) :- has_pre(N), not removed(N).
tpre(N) :- new_pre(N, _, _).

% resources of added leaves come from the target's command table
tuses(N, R) :- l(N, _, T, _), lt(T, _, _, _, _, R), R != 0, not removed(N).
tuses(N, R) :- iu(N, R), not removed(N).
tuses(N, R) :- new_command(N, C), command_uses(C, R), R != "$arm", R != "$hand".
tuses(N, A) :- new_command(N, C), command_uses(C, "$arm"), tmanipulator(N, M), manipulator(M, A, _).
tuses(N, H) :- new_command(N, C), command_uses(C, "$hand"), tmanipulator(N, M), manipulator(M, _, H).

% where added nodes sit
tparent(N, P) :- i(N, P, _, _), not removed(N).
tparent(N, P) :- l(N, P, _, _), not removed(N).
% before / after / alternative: in the ingress's seat (under the ingress's parent); first / last / under:
% in a seat of the ingress itself
beside_ingress(before). beside_ingress(after). beside_ingress(alternative).
inside_ingress(first). inside_ingress(last). inside_ingress(under).
tparent(N, P) :- insert(_, N, W, I, _), beside_ingress(W), tparent(I, P).
tparent(N, I) :- insert(_, N, W, I, _), inside_ingress(W).

% --- rule dependencies --------------------------------------------------------------------------
% a rule consumed another's output when its ingress, or a node its condition read, was added by it
consumes(R, R2) :- activated(R, I), origin(I, R2), R != R2.
consumes(R, R2) :- uses_output(R, N), origin(N, R2), R != R2.
dep(R, R2) :- depends_on(R, R2).
dep(R, R3) :- dep(R, R2), depends_on(R2, R3).
undeclared(R, R2) :- consumes(R, R2), not dep(R, R2).
cyclic(R) :- dep(R, R).
applied(R) :- activated(R, _).

#show rule/2.
#show depends_on/2.
#show applied/1.
#show consumes/2.
#show undeclared/2.
#show cyclic/1.
#show insert/5.
#show remove/2.
#show new_command/2.
#show new_kind/2.
#show new_param/3.
#show new_manipulator/2.
#show new_pre/3.
#show new_guard/2.
#show new_text/3.
#show new_topic/2.
#show new_reads/3.
#show new_writes/3.
