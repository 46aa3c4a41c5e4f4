% Main motion Peel: the acting hand holds a peeler, the food lies on a cutting board at the work space.
% Roles: object, object2 ... (the foods), tool (a peeler), target (the cutting board).
main_motion(peel).
default_needs(I,object,food) :- instruction(I,peel).
default_needs(I,tool,peeler) :- instruction(I,peel).
default_needs(I,target,cutting_board) :- instruction(I,peel).
pre(I,held(tool)) :- instruction(I,peel).
pre(I,on(R,target)) :- instruction(I,peel), ingredient_role(I,R).
pre(I,at_type(target,work_space)) :- instruction(I,peel).
effect(I,state(R,peeled)) :- instruction(I,peel), ingredient_role(I,R).
duration(I,10*N) :- instruction(I,peel), ingredient_count(I,N).
% the peeler and the board: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- instruction(I,peel).
instrument(I,target) :- instruction(I,peel).
