% Main motion TurnOn (seed 000, 4.2): a free hand turns an appliance's switch on.
% Roles: object (the appliance).
% Inserted wherever a unit needs an appliance on ("heat ... over high heat" needs the stove on).
main_motion(turn_on).
establishes(turn_on,state(object,on)).
default_needs(I,object,appliance) :- instruction(I,turn_on).
pre(I,free_hand) :- instruction(I,turn_on).
effect(I,state(object,on)) :- instruction(I,turn_on).
effect(I,unstate(object,off)) :- instruction(I,turn_on).
duration(I,2) :- instruction(I,turn_on).
