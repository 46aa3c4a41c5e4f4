% Main motion Rest (rest, stand, wait, proof): the food rests by itself where it lies.  No hand
% takes part (handless/1): the unit keeps only the food busy, and the hands work on meanwhile, so
% that "let the dough rest for 30 minutes, then chop the onion" chops while the dough rests.
% What rests lies somewhere, not in a hand (loose).
% Roles: object (what rests).  Duration: the text's ("for 30 minutes": text_duration/2), else 5 minutes.
main_motion(rest).
handless(I) :- instruction(I,rest).
default_needs(I,object,physical_object) :- instruction(I,rest).
pre(I,loose(R)) :- instruction(I,rest), ingredient_role(I,R).
effect(I,state(R,rested)) :- instruction(I,rest), ingredient_role(I,R).
duration(I,S) :- instruction(I,rest), text_duration(I,S).
duration(I,300) :- instruction(I,rest), not text_duration(I,_).
