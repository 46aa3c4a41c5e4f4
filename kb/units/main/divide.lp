% Main motion Divide ("divide the dough into 12 portions", "divide the salad among 4 plates"): a free
% hand parts the food, which lies on the work space, into portions; or, given a target ("among the
% plates", "between two bowls"), puts it out into the target.  The food becomes divided.
% Roles: object (the food), target (where the portions go, when the text names it).
% Parameter: manner (the portions, "12 equal portions").
main_motion(divide).
divides(I) :- instruction(I,divide).
divides_into(I) :- divides(I), mention(I,target,_).
default_needs(I,object,food) :- divides(I).
pre(I,free_hand) :- divides(I).
pre(I,at_type(R,work_space)) :- divides(I), not divides_into(I), ingredient_role(I,R).
pre(I,accessible(R)) :- divides_into(I), ingredient_role(I,R).
pre(I,accessible(target)) :- divides_into(I).
effect(I,on(R,target)) :- divides_into(I), ingredient_role(I,R).
effect(I,state(R,divided)) :- divides(I), ingredient_role(I,R).
duration(I,6*N) :- divides(I), ingredient_count(I,N).
