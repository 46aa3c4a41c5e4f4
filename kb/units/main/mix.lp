% Main motion Mix ("mix", "whisk", "combine"): the ingredients are in one container out of storage
% and the acting hand holds a mixing tool; they become mixed.
% Roles: object, object2, object3 ... (the ingredients), target (the bowl), tool (a whisk or spoon).
main_motion(mix).
default_needs(I,target,container) :- instruction(I,mix).
default_needs(I,tool,whisk) :- instruction(I,mix).
% a vessel the text does not name holds nothing at first but what is mixed -- the egg is not whisked
% in the cup of oil, nor the tomato mixed in the jug of water -- and is a bowl when one is free so,
% or what already holds the ingredients
named_class(I,R,C) :- instruction(I,mix), mention(I,R,C), object_role(R).
named_class(I,R,C) :- instruction(I,mix), same_object(I,R,J,R2), object_role(R), names(J,R2,C).
names(J,R,C) :- mention(J,R,C).
names(J,R,C) :- same_object(J,R,K,R2), names(K,R2,C).
mixed_kind(I,O) :- named_class(I,_,C), isa(O,C).
holds_other(I,C) :- instruction(I,mix), not mention(I,target,_), init(at(O,C)), object(C), not mixed_kind(I,O).
holds_mixed(I,C) :- instruction(I,mix), init(at(O,C)), object(C), mixed_kind(I,O).
free_bowl(I) :- instruction(I,mix), not mention(I,target,_), isa(B,bowl), not holds_other(I,B), not mixed_kind(I,B).
unfit(I,target,C) :- holds_other(I,C).
unfit(I,target,C) :- free_bowl(I), isa(C,container), not isa(C,bowl), not holds_mixed(I,C).
pre(I,held(tool)) :- instruction(I,mix).
pre(I,on(R,target)) :- instruction(I,mix), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,mix).
effect(I,state(R,mixed)) :- instruction(I,mix), ingredient_role(I,R).
duration(I,8) :- instruction(I,mix).
