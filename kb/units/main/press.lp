% Main motion Press ("press the mixture into the pie plate", "press the butter into the flour"): a
% free hand presses the food firmly into the target, where it then lies, or, with no target named
% ("press lightly", "press the dough ball to flatten"), down where it lies; it becomes pressed.
% Roles: object (the food), target (what it is pressed into, when the text names it).
main_motion(press).
presses(I) :- instruction(I,press).
presses_into(I) :- presses(I), mention(I,target,_).
default_needs(I,object,food) :- presses(I).
pre(I,free_hand) :- presses(I).
pre(I,accessible(R)) :- presses(I), ingredient_role(I,R).
pre(I,accessible(target)) :- presses_into(I).
effect(I,on(R,target)) :- presses_into(I), ingredient_role(I,R).
effect(I,state(R,pressed)) :- presses(I), ingredient_role(I,R).
duration(I,5) :- presses(I).
