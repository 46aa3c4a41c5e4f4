% Main motions that wait -- Rest (rest, stand, wait, proof), Cool (cool, refrigerate, chill, freeze)
% and SetAside (set aside, reserve): the food does the work by itself where it lies.  No hand takes
% part (handless/1): the unit keeps only the food busy and the hands work on meanwhile, so that "let
% the dough rest for 30 minutes, then chop the onion" chops while the dough rests.  What waits lies
% somewhere, not in a hand (loose): a hand does not keep holding it.  The table has no refrigerator,
% so chilling waits on the table too.
% Roles: object (what waits).  Duration: the text's ("for 30 minutes": text_duration/2), else 5 minutes
% of rest, 10 of cooling, and a moment for setting aside (until a later step takes the food).
% Effects: a rested food is rested; a cooled one cooled, and hot no more.
% (kb/foon_units/main/rest.lp replaces this file for FOON graphs, whose waits a hand does.)
main_motion(rest).
main_motion(cool).
main_motion(set_aside).
wait_default(rest,300).
wait_default(cool,600).
wait_default(set_aside,1).
waits(I,M) :- instruction(I,M), wait_default(M,_).
handless(I) :- waits(I,_).
default_needs(I,object,physical_object) :- waits(I,_).
pre(I,loose(R)) :- waits(I,_), ingredient_role(I,R).
effect(I,state(R,rested)) :- waits(I,rest), ingredient_role(I,R).
effect(I,state(R,cooled)) :- waits(I,cool), ingredient_role(I,R).
effect(I,unstate(R,hot)) :- waits(I,cool), ingredient_role(I,R).
duration(I,S) :- waits(I,_), text_duration(I,S).
duration(I,S) :- waits(I,M), wait_default(M,S), not text_duration(I,_).
