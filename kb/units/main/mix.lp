% Main motion Mix ("mix", "whisk", "combine"): the ingredients are in one container out of storage
% and the acting hand holds a mixing tool; they become mixed.
% Roles: object, object2, object3 ... (the ingredients), target (the bowl), tool (a whisk or spoon).
main_motion(mix).
default_needs(I,target,container) :- instruction(I,mix).
default_needs(I,tool,whisk) :- instruction(I,mix).
pre(I,held(tool)) :- instruction(I,mix).
pre(I,on(R,target)) :- instruction(I,mix), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,mix).
effect(I,state(R,mixed)) :- instruction(I,mix), ingredient_role(I,R).
duration(I,8) :- instruction(I,mix).
