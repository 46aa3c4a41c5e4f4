% Main motion Season ("season with salt", "sprinkle pepper over"): a free hand shakes the seasoning
% from its shaker over the food, which must be out of storage; the food becomes seasoned.
% Roles: object (the seasoning), source (its shaker), target (the food or the dish it is in).
main_motion(season).
default_needs(I,object,seasoning) :- instruction(I,season).
default_needs(I,source,container) :- instruction(I,season).
default_needs(I,target,physical_object) :- instruction(I,season).
pre(I,free_hand) :- instruction(I,season).
pre(I,on(object,source)) :- instruction(I,season).
pre(I,accessible(target)) :- instruction(I,season).
effect(I,state(target,seasoned)) :- instruction(I,season).
duration(I,3) :- instruction(I,season).
