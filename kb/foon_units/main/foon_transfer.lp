% FOON main motions that move food with a tool or the hand (seed 000, 3.1: FOON's units whose output
% puts an ingredient in another container): scoop, remove (scrape, discard, pull), take, drain, fill,
% spread (brush), coat (dip, spray, rub).  FOON-111 uses them; this file replaces the shipped library's
% units of them (remove from the heat to a dish; scoop, drain, fill, spread and coat as a text says
% them) for FOON graphs, whose output nodes say where the food lands.
% Roles: object, object2 ... (the food), tool (when the FOON unit names a utensil), target (the
% container it goes into, or it is worked in).
% Parameters: foon = moves (the food lands in the target; else it is already there),
% result = a state the FOON unit's output gives the food (any number).
main_motion(scoop).
main_motion(remove).
main_motion(take).
main_motion(drain).
main_motion(fill).
main_motion(spread).
main_motion(coat).
replaces(remove).
replaces(scoop).
replaces(drain).
replaces(fill).
replaces(spread).
replaces(coat).
foon_transfer_motion(scoop).
foon_transfer_motion(remove).
foon_transfer_motion(take).
foon_transfer_motion(drain).
foon_transfer_motion(fill).
foon_transfer_motion(spread).
foon_transfer_motion(coat).
foon_transfer(I) :- instruction(I,M), foon_transfer_motion(M).
foon_transfer_moves(I) :- foon_transfer(I), param(I,foon,moves), mention(I,target,_).
default_needs(I,object,physical_object) :- foon_transfer(I).
pre(I,held(tool)) :- foon_transfer(I), mention(I,tool,_).
pre(I,free_hand) :- foon_transfer(I), not mention(I,tool,_).
pre(I,accessible(target)) :- foon_transfer(I), mention(I,target,_).
pre(I,on(R,target)) :- foon_transfer(I), mention(I,target,_), not foon_transfer_moves(I), ingredient_role(I,R).
effect(I,on(R,target)) :- foon_transfer_moves(I), ingredient_role(I,R).
effect(I,state(R,S)) :- foon_transfer(I), ingredient_role(I,R), param(I,result,S).
duration(I,5) :- foon_transfer(I).
