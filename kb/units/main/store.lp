% Main motion Store ("store in an airtight container", "keep the cookies in a tin"): the object is
% put into the container the text names, as a Place does (place.lp).  "Store in the fridge" names no
% container the table has, and "store for up to a week" none at all: the unit gives those no
% duration, and the planner says so.
% Roles: object (what is stored), target (the container).
main_motion(store).
realised_as(I,place) :- instruction(I,store), mention_isa(I,target,container).
