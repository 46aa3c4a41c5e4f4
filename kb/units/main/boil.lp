% Main motion Boil: the food is in a pot of water on a stove that is on; it becomes boiled.
% Roles: object (what is boiled), target (a pot), heater (a stove); or, when the text names
% something else as the target ("boil the egg in the water"), target (what it boils in, in the pot
% too) and vessel (the pot).
main_motion(boil).
boils_in(I) :- instruction(I,boil), mention_isa(I,target,_), not mention_isa(I,target,container).
boil_pot(I,target) :- instruction(I,boil), not boils_in(I).
boil_pot(I,vessel) :- boils_in(I).
default_needs(I,object,physical_object) :- instruction(I,boil).
default_needs(I,target,pot) :- instruction(I,boil).
default_needs(I,vessel,pot) :- boils_in(I).
default_needs(I,heater,stove) :- instruction(I,boil).
pre(I,free_hand) :- instruction(I,boil).
pre(I,on(R,P)) :- boil_pot(I,P), ingredient_role(I,R).
pre(I,on(target,vessel)) :- boils_in(I).
pre(I,at_type(P,stove)) :- boil_pot(I,P).
pre(I,state(heater,on)) :- instruction(I,boil).
effect(I,state(R,boiled)) :- instruction(I,boil), ingredient_role(I,R).
duration(I,10) :- instruction(I,boil).
