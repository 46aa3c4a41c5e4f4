% Main motion SetAside (set aside, keep aside, reserve): the food waits where it lies until a later
% step takes it.  Nothing is done to it and no hand takes part (handless/1); it takes a moment unless
% the text says how long ("set aside for 10 minutes": text_duration/2).  What waits lies somewhere,
% not in a hand (loose): a hand does not keep holding it.
% Roles: object (what is set aside).
main_motion(set_aside).
handless(I) :- instruction(I,set_aside).
default_needs(I,object,physical_object) :- instruction(I,set_aside).
pre(I,loose(R)) :- instruction(I,set_aside), ingredient_role(I,R).
duration(I,S) :- instruction(I,set_aside), text_duration(I,S).
duration(I,1) :- instruction(I,set_aside), not text_duration(I,_).
