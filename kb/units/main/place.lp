% Main motion Place ("put the onion in the pan", "add the carrots to the pot"): a free hand takes
% the object and puts it into the target container, which stands out of storage.
% Roles: object, object2 ... (what is put in, one after the other), target.
% What is poured or sprinkled is not picked up by itself: "add the oil to the pan" pours it from
% its cup (pour.lp), "add salt to the tomato" shakes it from its shaker (season.lp) -- when every
% ingredient the text names is a liquid, or a seasoning that is none -- unless the instruction says
% how it is put there: a Place of FOON's (param foon; kb.foon has chosen it over a pour where the
% source is no container: the mustard on a spoon) or of a variant of its own stays a Place.
% A liquid named beside solids ("put the onion and the oil in the pan") is not lifted out of its
% vessel either: the hand puts the solids in, and the liquid must be in the target before
% (poured_in/2, an input node that pour.lp establishes: the planner adds the pour, an implied unit).
main_motion(place).
placed_as_said(I) :- instruction(I,place), param(I,variant,_).
placed_as_said(I) :- instruction(I,place), param(I,foon,_).
solid_named(I) :- instruction(I,place), object_role(R), mention_isa(I,R,physical_object),
                  not mention_isa(I,R,liquid).
dry_named(I) :- instruction(I,place), object_role(R), mention_isa(I,R,physical_object),
                not mention_isa(I,R,seasoning).
dry_named(I) :- instruction(I,place), object_role(R), mention_isa(I,R,liquid).
realised_as(I,pour) :- instruction(I,place), mention_isa(I,object,liquid), not solid_named(I),
                       not placed_as_said(I).
realised_as(I,season) :- instruction(I,place), mention_isa(I,object,seasoning), not dry_named(I),
                         not placed_as_said(I).
places(I) :- instruction(I,place), not realised_as(I,pour), not realised_as(I,season).
places(I) :- realised_as(I,place).
default_needs(I,object,physical_object) :- places(I).
default_needs(I,target,container) :- places(I).
pre(I,free_hand) :- places(I).
poured_in(I,R) :- places(I), ingredient_role(I,R), mention_isa(I,R,liquid), not placed_as_said(I).
placed(I,R) :- places(I), ingredient_role(I,R), not poured_in(I,R).
pre(I,loose(R)) :- placed(I,R).
pre(I,on(R,target)) :- poured_in(I,R).
pre(I,accessible(target)) :- places(I).
effect(I,on(R,target)) :- placed(I,R).
duration(I,4*N) :- places(I), N = #count{ R : placed(I,R) }.
