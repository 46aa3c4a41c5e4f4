% Main motion Season ("season with salt", "sprinkle pepper over", "season the tomato with salt"):
% a free hand shakes the seasoning from its shaker over the food, which must be out of storage; the
% food becomes seasoned.
% Roles: object (the seasoning), source (its shaker), target (the food or the dish it is in); or,
% when the text names the food first ("season the tomato with salt", "season the soup"): object
% (the food), object2 (the seasoning, the planner's to choose when the text names none), source.
% What is sprinkled need not be a seasoning ("sprinkle the cheese over the eggs").
% Reads mention/3 and mention_isa/3 (what the text named in which role).
main_motion(season).
% the object named is what gets seasoned when it is no seasoning and the text names no target for
% it ("sprinkle cheese over the pan" sprinkles the cheese) or names a seasoning beside it
food_first(I) :- instruction(I,season), mention(I,object,_), not mention_isa(I,object,seasoning),
                 not mention(I,target,_).
food_first(I) :- instruction(I,season), mention(I,object,_), not mention_isa(I,object,seasoning),
                 mention_isa(I,object2,seasoning).
seasoning_role(I,object) :- instruction(I,season), not food_first(I).
seasoning_role(I,object2) :- food_first(I).
seasoned_role(I,target) :- instruction(I,season), not food_first(I).
seasoned_role(I,object) :- food_first(I).
default_needs(I,R,seasoning) :- seasoning_role(I,R).
default_needs(I,source,container) :- instruction(I,season).
default_needs(I,R,physical_object) :- seasoned_role(I,R).
pre(I,free_hand) :- instruction(I,season).
pre(I,on(R,source)) :- seasoning_role(I,R).
pre(I,accessible(R)) :- seasoned_role(I,R).
effect(I,state(R,seasoned)) :- seasoned_role(I,R).
duration(I,3) :- instruction(I,season).
