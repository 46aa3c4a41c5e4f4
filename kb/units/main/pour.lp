% Main motion Pour (seed 000, Fig. 5): a free hand lifts the container the ingredient is in (the
% source), tilts it over the target container and puts it back; the ingredient ends in the target.
% The target must stand out of storage (on the work space or the stove).
% Roles: object, object2 ... (what is poured: "pour the mixture" pours all that was mixed), source
% (the container they are in), target (where they go).
% Inserted wherever a unit needs an ingredient in a container ("heat oil in a pan", seed 000, 4.2).
main_motion(pour).
establishes(pour,on(object,target)).
default_needs(I,object,physical_object) :- instruction(I,pour).
default_needs(I,source,container) :- instruction(I,pour).
default_needs(I,target,container) :- instruction(I,pour).
pre(I,free_hand) :- instruction(I,pour).
pre(I,on(R,source)) :- instruction(I,pour), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,pour).
effect(I,on(R,target)) :- instruction(I,pour), ingredient_role(I,R).
duration(I,5) :- instruction(I,pour).
