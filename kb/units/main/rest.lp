% Main motions that wait -- Rest (rest, stand, wait, proof) and Cool (cool, refrigerate, chill,
% freeze): the food does the work by itself where it lies.  No hand takes part (handless/1): the unit
% keeps only the food busy and the hands work on meanwhile, so that "let the dough rest for 30
% minutes, then chop the onion" chops while the dough rests.  What waits lies somewhere, not in a
% hand (loose): a hand does not keep holding it.  The table has no refrigerator, so chilling waits on
% the table too.
% Roles: object (what waits).  Duration: the text's ("for 30 minutes": text_duration/2), else 5
% minutes of rest and 10 of cooling.  Effects: a rested food is rested; a cooled one cooled, and hot
% no more.  (kb/foon_units/main/foon_wait.lp replaces this unit for FOON graphs, whose waits a hand does.)
main_motion(rest).
main_motion(cool).
rest_default(rest,300).
rest_default(cool,600).
rest_waits(I,M) :- instruction(I,M), rest_default(M,_).
handless(I) :- rest_waits(I,_).
default_needs(I,object,physical_object) :- rest_waits(I,_).
pre(I,loose(R)) :- rest_waits(I,_), ingredient_role(I,R).
effect(I,state(R,rested)) :- rest_waits(I,rest), ingredient_role(I,R).
effect(I,state(R,cooled)) :- rest_waits(I,cool), ingredient_role(I,R).
effect(I,unstate(R,hot)) :- rest_waits(I,cool), ingredient_role(I,R).
duration(I,S) :- rest_waits(I,_), text_duration(I,S).
duration(I,S) :- rest_waits(I,M), rest_default(M,S), not text_duration(I,_).
