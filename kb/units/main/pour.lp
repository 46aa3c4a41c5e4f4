% Main motion Pour (seed 000, Fig. 5): a free hand lifts the container the ingredient is in (the
% source), tilts it over the target container and puts it back; the ingredient ends in the target.
% The target must stand out of storage (on the work space or the stove).
% Roles: object, object2 ... (what is poured: "pour the mixture" pours all that was mixed), source
% (the container they are in), target (where they go).
% Inserted wherever a unit needs an ingredient in a container ("heat oil in a pan", seed 000, 4.2),
% and what "add the oil to the pan" asks (place.lp: a liquid is poured, not picked up).
main_motion(pour).
pours(I) :- instruction(I,pour).
pours(I) :- realised_as(I,pour).
establishes(pour,on(object,target)).
default_needs(I,object,physical_object) :- pours(I).
default_needs(I,source,container) :- pours(I).
default_needs(I,target,container) :- pours(I).
pre(I,free_hand) :- pours(I).
pre(I,on(R,source)) :- pours(I), ingredient_role(I,R).
pre(I,accessible(target)) :- pours(I).
effect(I,on(R,target)) :- pours(I), ingredient_role(I,R).
duration(I,5) :- pours(I).
% a pour the text does not ask for (an implied unit) pours only what the scene keeps in a container
% (the oil from its cup), not a food that lies in storage: that is put where it goes by hand, not
% first onto a plate to be poured from there onto the board
unfit(I,source,C) :- instruction(I,pour), not text(I), given(I,object,X), origin(X,P), place(P),
                     isa(C,container).
