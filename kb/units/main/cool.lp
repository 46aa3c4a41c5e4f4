% Main motion Cool (cool, refrigerate, chill, freeze): the food cools by itself where it lies, and
% is hot no more.  No hand takes part (handless/1): the hands work on meanwhile.  The table has no
% refrigerator, so chilling waits on the table too.  What cools lies somewhere, not in a hand (loose).
% Roles: object (what cools).  Duration: the text's ("chill for 2 hours": text_duration/2), else
% 10 minutes.
main_motion(cool).
handless(I) :- instruction(I,cool).
default_needs(I,object,physical_object) :- instruction(I,cool).
pre(I,loose(R)) :- instruction(I,cool), ingredient_role(I,R).
effect(I,state(R,cooled)) :- instruction(I,cool), ingredient_role(I,R).
effect(I,unstate(R,hot)) :- instruction(I,cool), ingredient_role(I,R).
duration(I,S) :- instruction(I,cool), text_duration(I,S).
duration(I,600) :- instruction(I,cool), not text_duration(I,_).
