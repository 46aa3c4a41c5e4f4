% FOON main motions that change a food (or a vessel) where it is, with a tool or the hand (seed 000,
% 3.1: FOON's state-changing units): open (uncover, unwrap), cover (close, wrap), flip, grind, crack,
% grate, squeeze, shape, roll, press, knead, mash, tear, pierce (poke), clean (wash, rinse, wipe),
% divide (portion a dish with a knife).  Crack's and flip's main_motion/1 are in crack.lp and flip.lp,
% which replace the shipped library's files of those names for FOON graphs (FOON cracks the egg where
% it is, or into the target it names; it flips a food where it is); this file replaces the shipped
% units of cover, roll, divide, knead, shape, press, mash, squeeze and clean (FOON's output node gives
% the states).
% Roles: object, object2 ... (what changes), tool (when named), target (the container it is in or
% lands in).  Parameters: foon = moves, result = the states the FOON unit's output gives.
main_motion(open).
main_motion(cover).
main_motion(grind).
main_motion(grate).
main_motion(squeeze).
main_motion(shape).
main_motion(roll).
main_motion(press).
main_motion(knead).
main_motion(mash).
main_motion(tear).
main_motion(pierce).
main_motion(clean).
main_motion(divide).
replaces(cover).
replaces(roll).
replaces(divide).
replaces(knead).
replaces(shape).
replaces(press).
replaces(mash).
replaces(squeeze).
replaces(clean).
foon_process_motion(open).
foon_process_motion(cover).
foon_process_motion(flip).
foon_process_motion(grind).
foon_process_motion(crack).
foon_process_motion(grate).
foon_process_motion(squeeze).
foon_process_motion(shape).
foon_process_motion(roll).
foon_process_motion(press).
foon_process_motion(knead).
foon_process_motion(mash).
foon_process_motion(tear).
foon_process_motion(pierce).
foon_process_motion(clean).
foon_process_motion(divide).
foon_process(I) :- instruction(I,M), foon_process_motion(M).
foon_process_moves(I) :- foon_process(I), param(I,foon,moves), mention(I,target,_).
default_needs(I,object,physical_object) :- foon_process(I).
pre(I,held(tool)) :- foon_process(I), mention(I,tool,_).
pre(I,free_hand) :- foon_process(I), not mention(I,tool,_).
pre(I,accessible(target)) :- foon_process(I), mention(I,target,_).
pre(I,on(R,target)) :- foon_process(I), mention(I,target,_), not foon_process_moves(I), ingredient_role(I,R).
effect(I,on(R,target)) :- foon_process_moves(I), ingredient_role(I,R).
effect(I,state(R,S)) :- foon_process(I), ingredient_role(I,R), param(I,result,S).
duration(I,6) :- foon_process(I).
