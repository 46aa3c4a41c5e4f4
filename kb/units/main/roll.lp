% Main motion Roll ("roll out the dough with a rolling pin", "roll the dough into 12 balls"), and
% its kind Flatten: the dough lies on the work space, and the acting hand rolls it out with a rolling
% pin, or, given a shape ("into balls", "into a log") or no pin at hand, rolls it by hand; it
% becomes rolled.
% Roles: object (the food), tool (the pin the text names; else a rolling pin when the scene has one
% and the text gives no shape).  Parameter: manner (the shape, "12 small balls").
main_motion(roll).
rolls(I) :- instruction(I,roll).
default_needs(I,object,food) :- rolls(I).
default_needs(I,tool,rolling_pin) :- rolls(I), isa(_,rolling_pin), not param(I,manner,_).
rolls_with(I) :- rolls(I), role_of(I,tool).
pre(I,held(tool)) :- rolls_with(I).
pre(I,free_hand) :- rolls(I), not rolls_with(I).
pre(I,at_type(R,work_space)) :- rolls(I), ingredient_role(I,R).
effect(I,state(R,rolled)) :- rolls(I), ingredient_role(I,R).
duration(I,8*N) :- rolls(I), ingredient_count(I,N).
% the rolling pin: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- rolls_with(I).
