% Sub-motion Grasp (seed 000, Table 2): a free hand takes a tool and keeps holding it.
%   grasp(O,H)   hand H grasps tool O (Fig. 2: the knife in storage becomes the knife in the hand)
% Defines: graspable(O) -- tools are held while they are used.
graspable(O) :- isa(O,tool).

action(grasp(O,H)) :- wanted(at(O,H)), graspable(O), hand(H).
motion(grasp(O,H),grasp) :- action(grasp(O,H)).
acting(grasp(O,H),H) :- action(grasp(O,H)).
pre(grasp(O,H),free(H)) :- action(grasp(O,H)).
pre(grasp(O,H),loose(O)) :- action(grasp(O,H)).
add(grasp(O,H),at(O,H)) :- action(grasp(O,H)).
uses(grasp(O,H),O) :- action(grasp(O,H)).
duration(grasp(O,H),2) :- action(grasp(O,H)).
prepares(grasp(O,H),O) :- action(grasp(O,H)).
