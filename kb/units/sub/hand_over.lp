% Sub-motion HandOver: one hand passes the tool it holds to the other, free hand.
%   hand_over(O,H1,H2)   hand H1 gives tool O to hand H2; both hands take part
hand_over_pair(O,H1,H2) :- action(grasp(O,H2)), hand(H1), H1 != H2.

action(hand_over(O,H1,H2)) :- hand_over_pair(O,H1,H2).
motion(hand_over(O,H1,H2),hand_over) :- action(hand_over(O,H1,H2)).
acting(hand_over(O,H1,H2),H2) :- action(hand_over(O,H1,H2)).
support(hand_over(O,H1,H2),H1) :- action(hand_over(O,H1,H2)).
pre(hand_over(O,H1,H2),at(O,H1)) :- action(hand_over(O,H1,H2)).
pre(hand_over(O,H1,H2),free(H2)) :- action(hand_over(O,H1,H2)).
add(hand_over(O,H1,H2),at(O,H2)) :- action(hand_over(O,H1,H2)).
uses(hand_over(O,H1,H2),O) :- action(hand_over(O,H1,H2)).
duration(hand_over(O,H1,H2),3) :- action(hand_over(O,H1,H2)).
prepares(hand_over(O,H1,H2),O) :- action(hand_over(O,H1,H2)).
