% Main motion Season ("season with salt", "sprinkle pepper over", "season the tomato with salt"):
% a free hand shakes the seasoning from its shaker over the food, which must be out of storage; the
% food becomes seasoned.
% Roles: object (the seasoning), source (its shaker), target (the food or the dish it is in); or,
% when the text names the food first ("season the tomato with salt", "season the soup"): object
% (the food), object2 (the seasoning, the planner's to choose when the text names none), source.
% What is sprinkled need not be a seasoning ("sprinkle the cheese over the eggs").
% Reads mention/3, mention_isa/3 and same_object/4 (what the text named or referred to in which role).
main_motion(season).
seasons(I) :- instruction(I,season).
seasons(I) :- realised_as(I,season).  % "add salt to the tomato" (place.lp)
% the object named (or referred to: "season it") is what gets seasoned when it is no seasoning and
% the text names a seasoning beside it, or no target for it ("sprinkle cheese over the pan" sprinkles
% the cheese)
food_first(I) :- seasons(I), not mention_isa(I,object,seasoning), mention_isa(I,object2,seasoning).
food_first(I) :- seasons(I), mention(I,object,_), not mention_isa(I,object,seasoning),
                 not mention(I,target,_).
food_first(I) :- seasons(I), same_object(I,object,_,_), not mention(I,target,_).
seasoning_role(I,object) :- seasons(I), not food_first(I).
seasoning_role(I,object2) :- food_first(I).
seasoned_role(I,target) :- seasons(I), not food_first(I).
seasoned_role(I,object) :- food_first(I).
default_needs(I,R,seasoning) :- seasoning_role(I,R).
default_needs(I,source,container) :- seasons(I).
default_needs(I,R,physical_object) :- seasoned_role(I,R).
pre(I,free_hand) :- seasons(I).
pre(I,on(R,source)) :- seasoning_role(I,R).
pre(I,accessible(R)) :- seasoned_role(I,R).
effect(I,state(R,seasoned)) :- seasoned_role(I,R).
duration(I,3) :- seasons(I).
% the shaker it is shaken from: only its means (another instruction that shares no more keeps no order with it)
instrument(I,source) :- seasons(I).
