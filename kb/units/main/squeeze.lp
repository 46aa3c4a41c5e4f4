% Main motion Squeeze ("squeeze the lemon over the fish", "squeeze the lime"), and its kind Extract: a
% free hand squeezes the fruit over the target the text names (its juice goes there), or where it
% lies; the fruit becomes squeezed, and a food the juice goes over seasoned.
% Roles: object (the fruit), target (the food or dish, when the text names one).
% Reads mention_isa/3.
main_motion(squeeze).
squeezes(I) :- instruction(I,squeeze).
squeezes_over(I) :- squeezes(I), mention(I,target,_).
default_needs(I,object,food) :- squeezes(I).
pre(I,free_hand) :- squeezes(I).
pre(I,accessible(R)) :- squeezes(I), ingredient_role(I,R).
pre(I,accessible(target)) :- squeezes_over(I).
effect(I,state(R,squeezed)) :- squeezes(I), ingredient_role(I,R).
effect(I,state(target,seasoned)) :- squeezes_over(I), mention_isa(I,target,food).
duration(I,4) :- squeezes(I).
