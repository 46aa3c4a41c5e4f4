% Sub-motion Release (seed 000, Table 2): a hand puts the tool it holds back where it came from,
% which frees the hand (Fig. 9 E-1: a hand that holds something can do nothing else).
%   release(O,H)   hand H puts tool O down at its home, the place it stood at first
% Defines: home(O,X).
home(O,X) :- origin(O,X).

action(release(O,H)) :- action(grasp(O,H)).
action(release(O,H)) :- init(at(O,H)), hand(H).
motion(release(O,H),release) :- action(release(O,H)).
acting(release(O,H),H) :- action(release(O,H)).
pre(release(O,H),at(O,H)) :- action(release(O,H)).
add(release(O,H),at(O,X)) :- action(release(O,H)), home(O,X).
uses(release(O,H),O) :- action(release(O,H)).
duration(release(O,H),2) :- action(release(O,H)).
