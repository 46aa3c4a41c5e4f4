% Main motions Remove ("remove from the heat", "remove the chicken to a plate") and Take ("take the pan
% off the heat", "take it to the table"), read alike.
% From the heat: the food stops cooking where it stands -- a free hand turns the stove off, and the
% vessel stays on it (carried out as TurnOff, so the plan and the robot show what the hand does).
% Roles: object (what comes off the heat: "remove it from the heat", the product of the step before;
% it is at the stove), heater (a stove).
% To a dish the text names ("remove to a platter"): a Place onto it (place.lp), as serve.lp does.
% From anything else ("remove the seeds", "remove from the oven") no unit does it.
main_motion(remove).
main_motion(take).
removes(I) :- instruction(I,remove).
removes(I) :- instruction(I,take).
remove_heat_word("heat").         remove_heat_word("Heat").
remove_heat_word("the heat").     remove_heat_word("the Heat").
remove_heat_word("the stove").    remove_heat_word("stove").
remove_heat_word("the burner").   remove_heat_word("burner").
remove_heat_word("the stovetop"). remove_heat_word("the hob").
remove_heat_word("the fire").     remove_heat_word("the flame").
off_the_heat(I) :- removes(I), param(I,from,W), remove_heat_word(W), not mention(I,target,_).
realised_as(I,turn_off) :- off_the_heat(I).
default_needs(I,object,physical_object) :- off_the_heat(I).
default_needs(I,heater,stove) :- off_the_heat(I).
pre(I,free_hand) :- off_the_heat(I).
pre(I,at_type(R,stove)) :- off_the_heat(I), ingredient_role(I,R).
effect(I,state(heater,off)) :- off_the_heat(I).
effect(I,unstate(heater,on)) :- off_the_heat(I).
duration(I,2) :- off_the_heat(I).
realised_as(I,place) :- removes(I), mention(I,target,_).
