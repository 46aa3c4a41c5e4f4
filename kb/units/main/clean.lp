% Main motion Clean, and its kinds Wash and Rinse ("wash the strawberries", "rinse the rice"): a free
% hand washes the object, out of storage (the table has no sink: the wash is done where it stands);
% it becomes clean, and dirty no more.
% Roles: object, object2 ... (what is washed).
main_motion(clean).
cleans(I) :- instruction(I,clean).
default_needs(I,object,physical_object) :- cleans(I).
pre(I,free_hand) :- cleans(I).
pre(I,accessible(R)) :- cleans(I), ingredient_role(I,R).
effect(I,state(R,clean)) :- cleans(I), ingredient_role(I,R).
effect(I,unstate(R,dirty)) :- cleans(I), ingredient_role(I,R).
duration(I,6*N) :- cleans(I), ingredient_count(I,N).
