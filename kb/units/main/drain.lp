% Main motion Drain ("drain the potatoes", "drain the pasta"), and its kind Strain: a free hand tips
% the liquid off the food, which stands out of storage; the food becomes drained.
% Roles: object (the food).
main_motion(drain).
drains(I) :- instruction(I,drain).
default_needs(I,object,food) :- drains(I).
pre(I,free_hand) :- drains(I).
pre(I,accessible(R)) :- drains(I), ingredient_role(I,R).
effect(I,state(R,drained)) :- drains(I), ingredient_role(I,R).
duration(I,5) :- drains(I).
