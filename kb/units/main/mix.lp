% Main motion Mix ("mix", "whisk", "combine"): the ingredients are in one container out of storage
% and the acting hand holds a mixing tool; they become mixed.
% Roles: object, object2, object3 ... (the ingredients), target (the bowl), tool (a whisk or spoon).
main_motion(mix).
default_needs(I,target,container) :- instruction(I,mix).
default_needs(I,tool,whisk) :- instruction(I,mix).
% a vessel the text does not name holds nothing at first but what is mixed (holds_other/2) -- the
% egg is not whisked in the cup of oil, nor the tomato mixed in the jug of water -- and is a bowl
% when one is free so, or what already holds every ingredient (the oil in its cup)
mix_free_bowl(I) :- instruction(I,mix), not mention(I,target,_), isa(B,bowl), not holds_other(I,B),
                    not ingredient_kind(I,B).
mix_lacks(I,C) :- instruction(I,mix), ingredient_role(I,R), isa(C,container), not holds_ingredient(I,R,C).
unfit(I,target,C) :- instruction(I,mix), not mention(I,target,_), holds_other(I,C).
unfit(I,target,C) :- mix_free_bowl(I), isa(C,container), not isa(C,bowl), mix_lacks(I,C).
pre(I,held(tool)) :- instruction(I,mix).
pre(I,on(R,target)) :- instruction(I,mix), ingredient_role(I,R).
pre(I,accessible(target)) :- instruction(I,mix).
effect(I,state(R,mixed)) :- instruction(I,mix), ingredient_role(I,R).
duration(I,8) :- instruction(I,mix).
% the whisk: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- instruction(I,mix).
