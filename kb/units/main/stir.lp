% Main motion Stir: the acting hand stirs what is in the container with a spoon.
% Roles: object (what is stirred), target (its container), tool (a spoon).
main_motion(stir).
default_needs(I,target,container) :- instruction(I,stir).
default_needs(I,tool,spoon) :- instruction(I,stir).
% a vessel the text does not name holds nothing at first but what is stirred (not the jug of water)
unfit(I,target,C) :- instruction(I,stir), not mention(I,target,_), holds_other(I,C).
pre(I,held(tool)) :- instruction(I,stir).
pre(I,on(R,target)) :- instruction(I,stir), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,stir).
effect(I,state(R,stirred)) :- instruction(I,stir), ingredient_role(I,R).
duration(I,6) :- instruction(I,stir).
% the spoon: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- instruction(I,stir).
