% Main motion Flip ("flip the pancake", "turn the pork over"): the acting hand turns the food over in
% its pan with a spatula; the food becomes flipped.
% Roles: object (the food), target (the pan it lies in: a frying pan unless the text names another
% vessel), tool (a spatula).
main_motion(flip).
default_needs(I,object,food) :- instruction(I,flip).
default_needs(I,target,frying_pan) :- instruction(I,flip).
default_needs(I,tool,spatula) :- instruction(I,flip).
pre(I,held(tool)) :- instruction(I,flip).
pre(I,on(R,target)) :- instruction(I,flip), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,flip).
effect(I,state(R,flipped)) :- instruction(I,flip), ingredient_role(I,R).
duration(I,4) :- instruction(I,flip).
% the spatula: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- instruction(I,flip).
