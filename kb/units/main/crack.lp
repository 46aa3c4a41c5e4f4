% Main motion Crack ("crack the egg into the bowl", "break two eggs into a bowl"): a free hand takes
% the egg, cracks it on the rim of the target container and empties it in; the egg ends in the
% target, cracked.
% Roles: object, object2 ... (the eggs, one after the other), target (a bowl unless the text names
% a container, and none that still holds something else the scene put in it: not the cup of oil).
main_motion(crack).
default_needs(I,object,food) :- instruction(I,crack).
default_needs(I,target,bowl) :- instruction(I,crack).
unfit(I,target,C) :- instruction(I,crack), not mention(I,target,_), holds_other(I,C).
pre(I,free_hand) :- instruction(I,crack).
pre(I,loose(R)) :- instruction(I,crack), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,crack).
effect(I,on(R,target)) :- instruction(I,crack), ingredient_role(I,R).
effect(I,state(R,cracked)) :- instruction(I,crack), ingredient_role(I,R).
effect(I,unstate(R,whole)) :- instruction(I,crack), ingredient_role(I,R).
duration(I,5*N) :- instruction(I,crack), ingredient_count(I,N).
