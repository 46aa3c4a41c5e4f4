% Main motion Scoop ("scoop the batter into the muffin pan", "scoop rice into bowls"), and its kind
% Dollop: the acting hand holds a spoon (or the scoop the text names) and spoons the food into the
% target, which stands out of storage; the food ends in the target.
% Roles: object, object2 ... (what is scooped), target (where it goes: a container), tool (a spoon).
main_motion(scoop).
scoops(I) :- instruction(I,scoop).
default_needs(I,object,food) :- scoops(I).
default_needs(I,target,container) :- scoops(I).
default_needs(I,tool,spoon) :- scoops(I).
pre(I,held(tool)) :- scoops(I).
pre(I,accessible(R)) :- scoops(I), ingredient_role(I,R).
pre(I,accessible(target)) :- scoops(I).
effect(I,on(R,target)) :- scoops(I), ingredient_role(I,R).
duration(I,5*N) :- scoops(I), ingredient_count(I,N).
% the spoon: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- scoops(I).
