% Main motion Mash ("mash the potatoes with a fork", "mash the bananas"): the food is in a vessel or on
% the work space, out of storage, and the acting hand crushes it with the tool the text names (else
% with a free hand: a masher the text leaves unsaid is not fetched); it becomes mashed.
% Roles: object, object2 ... (the foods), tool (when the text names one).
main_motion(mash).
mashes(I) :- instruction(I,mash).
mashes_with(I) :- mashes(I), mention(I,tool,_).
default_needs(I,object,food) :- mashes(I).
pre(I,held(tool)) :- mashes_with(I).
pre(I,free_hand) :- mashes(I), not mashes_with(I).
pre(I,accessible(R)) :- mashes(I), ingredient_role(I,R).
effect(I,state(R,mashed)) :- mashes(I), ingredient_role(I,R).
duration(I,8*N) :- mashes(I), ingredient_count(I,N).
instrument(I,tool) :- mashes_with(I).
