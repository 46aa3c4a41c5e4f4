% Main motion Heat (seed 000, 4.2 "heat oil in a frying pan over high heat"): what is heated stands
% on the stove -- in the vessel the text names ("in a frying pan", "heat the frying pan with oil"),
% or itself when it is the vessel ("heat the frying pan") -- the stove is on, and a free hand sets the heat
% (seed 000, 4.2: 5 s).  With a time in the text ("simmer for 20 minutes", "cook for 5 minutes") the
% stove heats it for that long by itself: no hand takes part, and the hands work on meanwhile.
% Roles: object (what is heated), target (the vessel, when the text names one), heater (a stove);
% or object (the vessel) and object2 ... (what goes into it), when the text names the vessel first.
% Parameters: heat = low | medium | high.
main_motion(heat).
in_vessel(I) :- instruction(I,heat), mention(I,target,_).
% "heat the frying pan with oil": the vessel is named first, what goes into it after
vessel_first(I) :- instruction(I,heat), not in_vessel(I), mention_isa(I,object,container), mention(I,object2,_).
default_needs(I,object,physical_object) :- instruction(I,heat).
default_needs(I,heater,stove) :- instruction(I,heat).
handless(I) :- instruction(I,heat), text_duration(I,_).
pre(I,free_hand) :- instruction(I,heat), not handless(I).
pre(I,on(R,target)) :- in_vessel(I), ingredient_role(I,R).
pre(I,at_type(target,stove)) :- in_vessel(I).
pre(I,on(R,object)) :- vessel_first(I), ingredient_role(I,R), R != object.
pre(I,at_type(object,stove)) :- vessel_first(I).
pre(I,at_type(R,stove)) :- instruction(I,heat), not in_vessel(I), not vessel_first(I), ingredient_role(I,R).
pre(I,state(heater,on)) :- instruction(I,heat).
effect(I,state(R,hot)) :- instruction(I,heat), ingredient_role(I,R).
duration(I,S) :- instruction(I,heat), text_duration(I,S).
duration(I,5) :- instruction(I,heat), not text_duration(I,_).
