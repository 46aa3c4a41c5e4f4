% Main motion Cover ("cover the bowl with plastic wrap", "cover the pot", "wrap the dough in foil",
% "seal the jar"): a free hand lays the cover over the object, where it stays; the object becomes
% covered.
% Roles: object (what is covered: a vessel or a food), tool (the cover: the lid, foil or wrap the
% text names; else a lid, when the scene has one -- the cover the text leaves unsaid).  With no
% cover named and no lid at hand ("cover and chill"), the hand covers the object with what it is
% given (no object of the scene is moved).
main_motion(cover).
default_needs(I,object,physical_object) :- instruction(I,cover).
default_needs(I,tool,lid) :- instruction(I,cover), isa(_,lid).
pre(I,free_hand) :- instruction(I,cover).
pre(I,accessible(R)) :- instruction(I,cover), ingredient_role(I,R).
% the cover is put on like a placed object: it lies loose somewhere first, and stays on the object
covers_with(I) :- instruction(I,cover), role_of(I,tool).
pre(I,loose(tool)) :- covers_with(I).
effect(I,on(tool,object)) :- covers_with(I).
effect(I,state(R,covered)) :- instruction(I,cover), ingredient_role(I,R).
duration(I,4) :- instruction(I,cover).
