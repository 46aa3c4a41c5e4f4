% Main motion StirFry (seed 000, 3.1.2 and 4.2): one hand stirs with a spatula while the other
% holds the pan on the stove; the food in the pan becomes fried.
% Roles: object (the food), target (a frying pan), tool (a spatula), heater (a stove); or, when
% the text names something else as the target ("fry the pork in oil"), target (what the food fries
% in, in the pan too) and pan (the frying pan).
main_motion(stir_fry).
stir_fries(I) :- instruction(I,stir_fry).
stir_fries(I) :- instruction(I,fry).
fries_in(I) :- stir_fries(I), mention_isa(I,target,_), not mention_isa(I,target,container).
fry_pan(I,target) :- stir_fries(I), not fries_in(I).
fry_pan(I,pan) :- fries_in(I).
default_needs(I,object,food) :- stir_fries(I).
default_needs(I,target,frying_pan) :- stir_fries(I).
default_needs(I,pan,frying_pan) :- fries_in(I).
default_needs(I,tool,spatula) :- stir_fries(I).
default_needs(I,heater,stove) :- stir_fries(I).
support_hand(I) :- stir_fries(I).
pre(I,held(tool)) :- stir_fries(I).
pre(I,on(R,P)) :- fry_pan(I,P), ingredient_role(I,R).
pre(I,on(target,pan)) :- fries_in(I).
pre(I,at_type(P,stove)) :- fry_pan(I,P).
pre(I,state(heater,on)) :- stir_fries(I).
effect(I,state(R,fried)) :- stir_fries(I), ingredient_role(I,R).
effect(I,unstate(R,raw)) :- stir_fries(I), ingredient_role(I,R).
duration(I,10) :- stir_fries(I).
% the spatula: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- stir_fries(I).
