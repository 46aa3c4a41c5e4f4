% Main motion AdjustHeat ("reduce the heat to low", "lower the heat to medium", "turn up the heat"):
% a free hand turns the switch of the stove, which must be on, to the level the text names; what
% stands on the stove stays there and goes on cooking.  The executor presses the switch as for TurnOn.
% Roles: object (the stove, when the text names it: "lower the heat" -- the heat is a HeatSource,
% which a stove is); else heater (a stove), and the object is what the text refers to, if anything
% ("fry the pork, then reduce the heat": the pork goes on frying), with no precondition.
% Parameters: heat = low | medium | high ... (the level turned to; none: the level stays).
main_motion(adjust_heat).
adjusted(I,object) :- instruction(I,adjust_heat), mention_isa(I,object,heat_source).
adjusted(I,heater) :- instruction(I,adjust_heat), not mention_isa(I,object,heat_source).
default_needs(I,R,stove) :- adjusted(I,R).
pre(I,free_hand) :- instruction(I,adjust_heat).
pre(I,state(R,on)) :- adjusted(I,R).
effect(I,state(R,on)) :- adjusted(I,R).
duration(I,2) :- instruction(I,adjust_heat).
