% Main motion Boil: the food is in a pot of water on a stove that is on; it becomes boiled.
% Roles: object (what is boiled), target (a pot), heater (a stove), water (what it boils in, in the
% pot too: "boil the egg" pours the water into the pot first); or, when the text names something
% else as the target ("boil the egg in the milk"), target (what it boils in) and vessel (the pot).
% A liquid boils by itself ("boil the water", "boil the milk"), as does what the text boils with a
% liquid ("boil the potatoes and the water").  The water is asked for only where the scene has some
% in a container to pour from: a FOON graph's pot often holds its water from the start, and its
% scene then has none to pour.
% A hand tends it for 10 s; with a time in the text ("boil for 10 minutes") the stove boils it for that
% long by itself: no hand takes part, and the hands work on meanwhile.
main_motion(boil).
boils_in(I) :- instruction(I,boil), mention_isa(I,target,_), not mention_isa(I,target,container).
boil_pot(I,target) :- instruction(I,boil), not boils_in(I).
boil_pot(I,vessel) :- boils_in(I).
liquid_boiled(I) :- instruction(I,boil), object_role(R), mention_isa(I,R,liquid).
water_to_pour :- isa(W,water), init(at(W,C)), isa(C,container).
boils_in_water(I) :- instruction(I,boil), not boils_in(I), not liquid_boiled(I), water_to_pour.
default_needs(I,water,water) :- boils_in_water(I).
pre(I,on(water,target)) :- boils_in_water(I).
default_needs(I,object,physical_object) :- instruction(I,boil).
default_needs(I,target,pot) :- instruction(I,boil).
default_needs(I,vessel,pot) :- boils_in(I).
default_needs(I,heater,stove) :- instruction(I,boil).
handless(I) :- instruction(I,boil), text_duration(I,_).
pre(I,free_hand) :- instruction(I,boil), not handless(I).
pre(I,on(R,P)) :- boil_pot(I,P), ingredient_role(I,R).
pre(I,on(target,vessel)) :- boils_in(I).
pre(I,at_type(P,stove)) :- boil_pot(I,P).
pre(I,state(heater,on)) :- instruction(I,boil).
effect(I,state(R,boiled)) :- instruction(I,boil), ingredient_role(I,R).
duration(I,S) :- instruction(I,boil), text_duration(I,S).
duration(I,10) :- instruction(I,boil), not text_duration(I,_).
