% Main motion Heat (seed 000, 4.2 "heat oil in a frying pan over high heat"): the ingredient is in
% a vessel that stands on the stove, the stove is on, and a free hand sets the heat.
% Roles: object (what is heated), target (the vessel, a frying pan unless the text says), heater (a stove).
% Parameters: heat = low | medium | high.
main_motion(heat).
default_needs(I,object,physical_object) :- instruction(I,heat).
default_needs(I,target,frying_pan) :- instruction(I,heat).
default_needs(I,heater,stove) :- instruction(I,heat).
pre(I,free_hand) :- instruction(I,heat).
pre(I,on(R,target)) :- instruction(I,heat), ingredient_role(I,R).
pre(I,at_type(target,stove)) :- instruction(I,heat).
pre(I,state(heater,on)) :- instruction(I,heat).
effect(I,state(R,hot)) :- instruction(I,heat), ingredient_role(I,R).
duration(I,5) :- instruction(I,heat).
