% Main motion TurnOff: a free hand turns an appliance's switch off -- whether it was on or not: a
% stove that is off is not first turned on to be turned off.
% Roles: object (the appliance).
main_motion(turn_off).
establishes(turn_off,state(object,off)).
default_needs(I,object,appliance) :- instruction(I,turn_off).
pre(I,free_hand) :- instruction(I,turn_off).
effect(I,state(object,off)) :- instruction(I,turn_off).
effect(I,unstate(object,on)) :- instruction(I,turn_off).
duration(I,2) :- instruction(I,turn_off).
