% Main motion Flip as FOON has it: the food is turned over where it is, with the tool FOON names (its
% output node gives the states).  This file replaces the shipped library's flip.lp (which turns the
% food over in a frying pan with a spatula) for FOON graphs; its rules are foon_process.lp's, with
% the other FOON motions that change a food where it is.
main_motion(flip).
