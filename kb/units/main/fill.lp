% Main motion Fill ("fill the pot with water", "fill the muffin liners with batter", "fill each
% tortilla with lettuce"), and its kind Stuff: a free hand puts the filling into the object -- a
% liquid poured from the vessel it is in, anything else put in by hand -- which stands out of
% storage; the filling ends in the object.
% Roles: object (what is filled: a vessel or a food), object2 (the filling), source (the vessel a
% liquid filling is poured from).  "Fill the pot" with no filling named is no fill the robot can do:
% the unit gives it no duration, and the planner says so.
% Reads mention/3 and mention_isa/3.
main_motion(fill).
fills(I) :- instruction(I,fill), mention(I,object2,_).
default_needs(I,object,container) :- instruction(I,fill).
fills_liquid(I) :- fills(I), mention_isa(I,object2,liquid).
default_needs(I,source,container) :- fills_liquid(I).
pre(I,free_hand) :- fills(I).
pre(I,accessible(object)) :- fills(I).
pre(I,on(object2,source)) :- fills_liquid(I).
pre(I,loose(object2)) :- fills(I), not fills_liquid(I).
effect(I,on(object2,object)) :- fills(I).
duration(I,5) :- fills(I).
