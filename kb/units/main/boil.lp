% Main motion Boil: the food is in a pot of water on a stove that is on; it becomes boiled.
% Roles: object (what is boiled), target (a pot), heater (a stove).
main_motion(boil).
default_needs(I,object,physical_object) :- instruction(I,boil).
default_needs(I,target,pot) :- instruction(I,boil).
default_needs(I,heater,stove) :- instruction(I,boil).
pre(I,free_hand) :- instruction(I,boil).
pre(I,on(R,target)) :- instruction(I,boil), ingredient_role(I,R).
pre(I,at_type(target,stove)) :- instruction(I,boil).
pre(I,state(heater,on)) :- instruction(I,boil).
effect(I,state(R,boiled)) :- instruction(I,boil), ingredient_role(I,R).
duration(I,10) :- instruction(I,boil).
