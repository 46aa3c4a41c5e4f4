% Main motion Place ("put the onion in the pan", "add the carrots to the pot"): a free hand takes
% the object and puts it into the target container, which stands out of storage.
% Roles: object, object2 ... (what is put in, one after the other), target.
main_motion(place).
default_needs(I,object,physical_object) :- instruction(I,place).
default_needs(I,target,container) :- instruction(I,place).
pre(I,free_hand) :- instruction(I,place).
pre(I,loose(R)) :- instruction(I,place), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,place).
effect(I,on(R,target)) :- instruction(I,place), ingredient_role(I,R).
duration(I,4*N) :- instruction(I,place), ingredient_count(I,N).
