% FOON seasoning that lands somewhere (seed 000, 3.1): when FOON's output node puts the seasoning in
% the target ("sprinkle worcestershire sauce" into the bowl, S in [bowl]), the Season unit's shake
% from the shaker leaves the seasoning in the target, besides seasoning it.
% Roles: object (the seasoning), source, target (as in kb/units/main/season.lp).
% Parameters: foon = moves (the translation's mark that the seasoning lands in the target).
effect(I,on(object,target)) :- instruction(I,season), param(I,foon,moves), mention(I,target,_).
