% Main motion Line ("line a baking tray with parchment paper", "line the muffin pan with paper
% liners"): a free hand lays the liner the text names in the pan, where it stays; the pan becomes
% lined.  (Line is a kind of Place in the ontology, but what is put is the liner, not the pan.)
% Roles: object (the pan or tray), tool (the liner: what the text names "with").  With no liner
% named ("line the tin") the pan is lined with what the hand is given (no object of the scene moves).
main_motion(line).
lines(I) :- instruction(I,line).
default_needs(I,object,container) :- lines(I).
lines_with(I) :- lines(I), mention(I,tool,_).
pre(I,free_hand) :- lines(I).
pre(I,accessible(object)) :- lines(I).
pre(I,loose(tool)) :- lines_with(I).
effect(I,on(tool,object)) :- lines_with(I).
effect(I,state(object,lined)) :- lines(I).
duration(I,5) :- lines(I).
