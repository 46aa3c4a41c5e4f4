% Main motion StirFry (seed 000, 3.1.2 and 4.2): one hand stirs with a spatula while the other
% holds the pan on the stove; the food in the pan becomes fried.
% Roles: object (the food), target (a frying pan), tool (a spatula), heater (a stove).
main_motion(stir_fry).
stir_fries(I) :- instruction(I,stir_fry).
stir_fries(I) :- instruction(I,fry).
default_needs(I,object,food) :- stir_fries(I).
default_needs(I,target,frying_pan) :- stir_fries(I).
default_needs(I,tool,spatula) :- stir_fries(I).
default_needs(I,heater,stove) :- stir_fries(I).
support_hand(I) :- stir_fries(I).
pre(I,held(tool)) :- stir_fries(I).
pre(I,on(R,target)) :- stir_fries(I), ingredient_role(I,R).
pre(I,at_type(target,stove)) :- stir_fries(I).
pre(I,state(heater,on)) :- stir_fries(I).
effect(I,state(R,fried)) :- stir_fries(I), ingredient_role(I,R).
effect(I,unstate(R,raw)) :- stir_fries(I), ingredient_role(I,R).
duration(I,10) :- stir_fries(I).
