% Main motion Knead ("knead the dough for 2 minutes", "knead until smooth"): the dough lies on the work
% space and a free hand kneads it; it becomes kneaded.
% Roles: object (the dough, or the food the text names).  Duration: the text's, else 2 minutes.
main_motion(knead).
kneads(I) :- instruction(I,knead).
default_needs(I,object,dough) :- kneads(I).
pre(I,free_hand) :- kneads(I).
pre(I,at_type(R,work_space)) :- kneads(I), ingredient_role(I,R).
effect(I,state(R,kneaded)) :- kneads(I), ingredient_role(I,R).
duration(I,S) :- kneads(I), text_duration(I,S).
duration(I,120) :- kneads(I), not text_duration(I,_).
