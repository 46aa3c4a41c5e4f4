% Main motion Cut (seed 000, Fig. 3 "cut potato in half"): the food lies on a cutting board at the
% work space and the acting hand holds a knife; the food's state becomes the cut it asked for.
% Roles: object, object2 ... (the foods: "dice the onion and the garlic"), tool (a knife), target
% (the cutting board).
% Parameters: manner = half | slices | sliced | chopped | diced | minced (any other, or none: chopped).
main_motion(cut).
default_needs(I,object,food) :- instruction(I,cut).
default_needs(I,tool,knife) :- instruction(I,cut).
default_needs(I,target,cutting_board) :- instruction(I,cut).
pre(I,held(tool)) :- instruction(I,cut).
pre(I,on(R,target)) :- instruction(I,cut), ingredient_role(I,R).
pre(I,at_type(target,work_space)) :- instruction(I,cut).

cut_state(I,cut_half) :- instruction(I,cut), param(I,manner,half).
cut_state(I,sliced) :- instruction(I,cut), param(I,manner,slices).
cut_state(I,sliced) :- instruction(I,cut), param(I,manner,sliced).
cut_state(I,chopped) :- instruction(I,cut), param(I,manner,chopped).
cut_state(I,diced) :- instruction(I,cut), param(I,manner,diced).
cut_state(I,chopped) :- instruction(I,cut), param(I,manner,minced).
% any other cut ("into pieces", "into chunks", or none said) chops
cut_word(half). cut_word(slices). cut_word(sliced). cut_word(chopped). cut_word(diced). cut_word(minced).
cut_named(I) :- instruction(I,cut), param(I,manner,M), cut_word(M).
cut_state(I,chopped) :- instruction(I,cut), not cut_named(I).
effect(I,state(R,S)) :- cut_state(I,S), ingredient_role(I,R).
effect(I,unstate(R,whole)) :- instruction(I,cut), ingredient_role(I,R).

% each food takes its own cuts
duration(I,6*N) :- instruction(I,cut), ingredient_count(I,N), param(I,manner,half).
duration(I,10*N) :- instruction(I,cut), ingredient_count(I,N), not param(I,manner,half).
% the knife and the board: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- instruction(I,cut).
instrument(I,target) :- instruction(I,cut).
