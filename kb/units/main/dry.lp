% Main motion Dry ("dry the lettuce"), and its kind Pat ("pat the chicken dry with paper towels"): the
% acting hand wipes the food with the towel the text names (else with a free hand); the food, out
% of storage, becomes dried.
% Roles: object (the food), tool (the towel, when the text names one).
main_motion(dry).
dries(I) :- instruction(I,dry).
default_needs(I,object,food) :- dries(I).
dries_with(I) :- dries(I), mention(I,tool,_).
pre(I,held(tool)) :- dries_with(I).
pre(I,free_hand) :- dries(I), not dries_with(I).
pre(I,accessible(R)) :- dries(I), ingredient_role(I,R).
effect(I,state(R,dried)) :- dries(I), ingredient_role(I,R).
duration(I,4*N) :- dries(I), ingredient_count(I,N).
instrument(I,tool) :- dries_with(I).
