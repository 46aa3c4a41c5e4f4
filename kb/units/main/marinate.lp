% Main motion Marinate ("marinate the chicken for 1 hour"), and its kinds Brine, Pickle and Cure: the
% food soaks by itself where it lies.  No hand takes part (handless/1, as in rest.lp): the hands work
% on meanwhile.  Roles: object (the food), target (the marinade it soaks in, when the text names one:
% the food must lie in it).  Duration: the text's, else 30 minutes.  The food becomes marinated.
main_motion(marinate).
marinates(I) :- instruction(I,marinate).
handless(I) :- marinates(I).
default_needs(I,object,food) :- marinates(I).
pre(I,loose(R)) :- marinates(I), ingredient_role(I,R).
pre(I,on(R,target)) :- marinates(I), mention(I,target,_), ingredient_role(I,R).
effect(I,state(R,marinated)) :- marinates(I), ingredient_role(I,R).
duration(I,S) :- marinates(I), text_duration(I,S).
duration(I,1800) :- marinates(I), not text_duration(I,_).
