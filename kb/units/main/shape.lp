% Main motion Shape ("shape the dough into a ball", "form 4 patties"), and its kind Pipe: a free hand
% forms the food into the shape the text gives, on the work space, or on the tray the text names
% ("shape into a loaf on the baking sheet"), where it then lies; the food becomes shaped.
% Roles: object (the food), target (the tray, when the text names a container).
% Parameter: manner (the shape: "a ball", "4 equal-sized oval patties").
% Reads mention_isa/3.
main_motion(shape).
shapes(I) :- instruction(I,shape).
shapes_on(I) :- shapes(I), mention_isa(I,target,container).
default_needs(I,object,food) :- shapes(I).
pre(I,free_hand) :- shapes(I).
pre(I,at_type(R,work_space)) :- shapes(I), not shapes_on(I), ingredient_role(I,R).
pre(I,accessible(target)) :- shapes_on(I).
effect(I,on(R,target)) :- shapes_on(I), ingredient_role(I,R).
effect(I,state(R,shaped)) :- shapes(I), ingredient_role(I,R).
duration(I,8*N) :- shapes(I), ingredient_count(I,N).
