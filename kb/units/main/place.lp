% Main motion Place ("put the onion in the pan", "add the carrots to the pot"): a free hand takes
% the object and puts it into the target container, which stands out of storage.
% Roles: object, target.
main_motion(place).
default_needs(I,object,physical_object) :- instruction(I,place).
default_needs(I,target,container) :- instruction(I,place).
pre(I,free_hand) :- instruction(I,place).
pre(I,loose(object)) :- instruction(I,place).
pre(I,accessible(target)) :- instruction(I,place).
effect(I,on(object,target)) :- instruction(I,place).
duration(I,4) :- instruction(I,place).
