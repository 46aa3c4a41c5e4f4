% Main motion Coat ("coat the chicken in flour", "coat the shrimp with the spices"), and its kinds
% Grease ("grease the pan with butter", "grease a baking dish"), Dredge, Glaze, Baste, Rub, Spray
% and Dip: a free hand turns the object in the coating, or rubs the coating over it; the object
% becomes coated.
% Roles: object (what is coated: a food, or the pan that is greased), object2 (the coating the text
% names with "with"), or target (a food, seasoning or liquid the text names with "in": "dredge in
% flour").  With no coating named ("grease a baking dish") the hand coats the object with what it
% is given (no object of the scene is moved).
% Reads mention/3 and mention_isa/3.
main_motion(coat).
coats(I) :- instruction(I,coat).
default_needs(I,object,physical_object) :- coats(I).
coating(I,object2) :- coats(I), mention(I,object2,_).
coating_in_target(I) :- coats(I), not mention(I,object2,_), mention_isa(I,target,food).
coating_in_target(I) :- coats(I), not mention(I,object2,_), mention_isa(I,target,seasoning).
coating_in_target(I) :- coats(I), not mention(I,object2,_), mention_isa(I,target,liquid).
coating(I,target) :- coating_in_target(I).
pre(I,free_hand) :- coats(I).
pre(I,accessible(object)) :- coats(I).
pre(I,accessible(R)) :- coating(I,R).
effect(I,state(object,coated)) :- coats(I).
duration(I,5) :- coats(I).
