% FOON main motions in which food waits while something else works on it (seed 000, 3.1): cool
% (chill, refrigerate, freeze), soak (brew), rest (sit), thaw.  A free hand sets the food aside in
% its container; the food gets the states of the FOON unit's output.
% Roles: object, object2 ... (the food), target (its container).  Parameters: foon, result.
% It replaces the shipped kb/units/main/rest.lp (waits no hand takes part in) for FOON graphs: a
% FOON unit names the container and the tool, and its output where the food goes.
main_motion(cool).
main_motion(soak).
main_motion(rest).
main_motion(thaw).
replaces(cool).
replaces(rest).
foon_wait_motion(cool).
foon_wait_motion(soak).
foon_wait_motion(rest).
foon_wait_motion(thaw).
foon_wait(I) :- instruction(I,M), foon_wait_motion(M).
foon_wait_moves(I) :- foon_wait(I), param(I,foon,moves), mention(I,target,_).
default_needs(I,object,physical_object) :- foon_wait(I).
pre(I,held(tool)) :- foon_wait(I), mention(I,tool,_).
pre(I,free_hand) :- foon_wait(I), not mention(I,tool,_).
pre(I,accessible(target)) :- foon_wait(I), mention(I,target,_).
pre(I,on(R,target)) :- foon_wait(I), mention(I,target,_), not foon_wait_moves(I), ingredient_role(I,R).
effect(I,on(R,target)) :- foon_wait_moves(I), ingredient_role(I,R).
effect(I,state(R,S)) :- foon_wait(I), ingredient_role(I,R), param(I,result,S).
duration(I,3) :- foon_wait(I).
