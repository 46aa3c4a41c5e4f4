% Rule localise_before_grasp (seed 002, IV.C, mandatory): localise an object before grasping it.
% A macro operator holds no sensing actions: the demonstrator saw the object (closed-world
% assumption), the robot has to localise it first.
%   P (pattern):   a grasp leaf G that names its object O
%   I (ingress):   G
%   C (condition): true
%   A (action):    add a leaf localise(O) before the approach beside G (its pick's) (else right before G);
%                  it has the precondition visible(O) and writes the pose to the slot pose_O
% Reads: tkind/2, tleaf/1, tparam/3, tmanipulator/2, parent/2, kind/2, inner/1 (see tree_rules.lp).
% Defines: rule/2, activated/2, insert/5, new_command/2, new_kind/2, new_param/3,
%   new_manipulator/2, new_pre/3, new_writes/3.
rule(localise_before_grasp, mandatory).

activated(localise_before_grasp, G) :- tkind(G, grasp), tleaf(G), tparam(G, object, _).

% where: before the pick's approach, so the approach can use the pose
approach_of(G, A) :- kind(G, grasp), parent(G, P), parent(A, P), kind(A, approach), inner(A).
has_approach(G) :- approach_of(G, _).
insert(localise_before_grasp, localise(G), before, A, 15) :-
    activated(localise_before_grasp, G), approach_of(G, A).
insert(localise_before_grasp, localise(G), before, G, 15) :-
    activated(localise_before_grasp, G), not has_approach(G).

new_command(localise(G), localise) :- activated(localise_before_grasp, G).
new_kind(localise(G), localise) :- activated(localise_before_grasp, G).
new_param(localise(G), object, O) :- activated(localise_before_grasp, G), tparam(G, object, O).
new_manipulator(localise(G), M) :- activated(localise_before_grasp, G), tmanipulator(G, M).
new_pre(localise(G), visible, (O,)) :- activated(localise_before_grasp, G), tparam(G, object, O).
new_writes(localise(G), pose, pose(O)) :- activated(localise_before_grasp, G), tparam(G, object, O).
