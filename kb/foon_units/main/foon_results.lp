% FOON results (seed 000, 3.1): a FOON unit's output node names the states it gives its objects; the
% translation passes them as result parameters, and whatever unit carries the instruction out (pour,
% place, heat ...) gives them to its ingredients, as FOON's output node says.
% Parameters: result = a state (any number).  Only FOON instructions have them.
effect(I,state(R,S)) :- instruction(I,_), ingredient_role(I,R), param(I,result,S).
