% Main motion Crack as FOON has it (FOON-111's crack): the egg is cracked where it is (its output
% node: cracked), or into the container FOON names; a later FOON unit pours it on.  This file
% replaces the shipped library's crack.lp (which cracks into a bowl) for FOON graphs; its rules are
% foon_process.lp's, with the other FOON motions that change a food where it is.
main_motion(crack).
% as the shipped crack.lp: the egg is cracked, no longer whole (FOON's "uncracked" is sous:whole)
effect(I,state(R,cracked)) :- instruction(I,crack), ingredient_role(I,R).
effect(I,unstate(R,whole)) :- instruction(I,crack), ingredient_role(I,R).
