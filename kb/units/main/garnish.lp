% Main motion Garnish ("garnish with basil leaves", "garnish the soup with parsley"), and its kind
% Decorate: a free hand puts the garnish on the dish, which stands out of storage.
% Roles: object (the garnish), target (the dish: a plate unless the text names one); or, when
% the text names the dish first ("garnish the soup with parsley"), object (the dish) and object2
% (the garnish).
% Reads mention/3.
main_motion(garnish).
garnishes(I) :- instruction(I,garnish).
dish_first(I) :- garnishes(I), mention(I,object2,_).
garnish_role(I,object) :- garnishes(I), not dish_first(I).
garnish_role(I,object2) :- dish_first(I).
dish_role(I,target) :- garnishes(I), not dish_first(I).
dish_role(I,object) :- dish_first(I).
default_needs(I,object,physical_object) :- garnishes(I).
default_needs(I,target,plate) :- garnishes(I), not dish_first(I).
pre(I,free_hand) :- garnishes(I).
pre(I,loose(G)) :- garnish_role(I,G).
pre(I,accessible(D)) :- dish_role(I,D).
effect(I,on(G,D)) :- garnish_role(I,G), dish_role(I,D).
duration(I,3) :- garnishes(I).
