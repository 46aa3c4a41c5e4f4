% Main motion Cut (seed 000, Fig. 3 "cut potato in half"): the food lies on a cutting board at the
% work space and the acting hand holds a knife; the food's state becomes the cut it asked for.
% Roles: object (the food), tool (a knife), target (the cutting board).
% Parameters: manner = half | slices | chopped | diced | minced (default: pieces).
main_motion(cut).
default_needs(I,object,food) :- instruction(I,cut).
default_needs(I,tool,knife) :- instruction(I,cut).
default_needs(I,target,cutting_board) :- instruction(I,cut).
pre(I,held(tool)) :- instruction(I,cut).
pre(I,on(object,target)) :- instruction(I,cut).
pre(I,at_type(target,work_space)) :- instruction(I,cut).

cut_state(I,cut_half) :- instruction(I,cut), param(I,manner,half).
cut_state(I,sliced) :- instruction(I,cut), param(I,manner,slices).
cut_state(I,sliced) :- instruction(I,cut), param(I,manner,sliced).
cut_state(I,chopped) :- instruction(I,cut), param(I,manner,chopped).
cut_state(I,diced) :- instruction(I,cut), param(I,manner,diced).
cut_state(I,chopped) :- instruction(I,cut), param(I,manner,minced).
cut_state(I,chopped) :- instruction(I,cut), not param(I,manner,_).
effect(I,state(object,S)) :- cut_state(I,S).
effect(I,unstate(object,whole)) :- instruction(I,cut).

duration(I,6) :- instruction(I,cut), param(I,manner,half).
duration(I,10) :- instruction(I,cut), not param(I,manner,half).
