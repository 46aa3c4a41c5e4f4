% Rule open_hand_before_grasp (seed 002, IV.C, mandatory): open the hand prior to each grasp.
%   P (pattern):   a grasp leaf G
%   I (ingress):   G
%   C (condition): true
%   A (action):    search the appropriate tree location (before the approach beside G (its pick's), so the
%                  open fingers do not hit the object; else right before G) and add open_hand there
% Reads: tkind/2, tleaf/1, tmanipulator/2, parent/2, kind/2, inner/1.
% Defines: rule/2, activated/2, insert/5, new_command/2, new_kind/2, new_param/3, new_manipulator/2.
rule(open_hand_before_grasp, mandatory).

activated(open_hand_before_grasp, G) :- tkind(G, grasp), tleaf(G).

approach_of(G, A) :- kind(G, grasp), parent(G, P), parent(A, P), kind(A, approach), inner(A).
has_approach(G) :- approach_of(G, _).
insert(open_hand_before_grasp, open_hand(G), before, A, 20) :-
    activated(open_hand_before_grasp, G), approach_of(G, A).
insert(open_hand_before_grasp, open_hand(G), before, G, 20) :-
    activated(open_hand_before_grasp, G), not has_approach(G).

new_command(open_hand(G), open_hand) :- activated(open_hand_before_grasp, G).
new_kind(open_hand(G), open_hand) :- activated(open_hand_before_grasp, G).
new_manipulator(open_hand(G), M) :- activated(open_hand_before_grasp, G), tmanipulator(G, M).
new_param(open_hand(G), hand, M) :- activated(open_hand_before_grasp, G), tmanipulator(G, M).
