% Main motion Spread ("spread the butter on the bread", "spread the sauce over the noodles"), and its
% kinds Brush ("brush the pork with oil", "brush the glaze over the ham") and Frost: the acting
% hand holds a knife (a brush to brush with) and spreads the stuff over the surface; the stuff lies
% spread on it, and a food it covers becomes coated.
% Roles: object (the stuff), target (the surface); or, when the text names the stuff with "with" and
% no surface after it ("brush the pork with oil"), object (the surface) and object2 (the stuff).  A
% brush with neither ("brush each crust") brushes its object; a spread with no surface ("spread the
% butter") spreads its object where it lies.  Tool: the one the text names; else a knife to spread,
% and to brush a pastry brush when the scene has one, else a spoon.
% Reads mention/3, param/3 (variant: brush, frost) and isa/2.
main_motion(spread).
spreads(I) :- instruction(I,spread).
brushes(I) :- spreads(I), param(I,variant,brush).
surface_first(I) :- spreads(I), mention(I,object2,_), not mention(I,target,_).
surface_first(I) :- brushes(I), not mention(I,object2,_), not mention(I,target,_).
stuff(I,object) :- spreads(I), not surface_first(I).
stuff(I,object2) :- surface_first(I), mention(I,object2,_).
surface(I,target) :- spreads(I), not surface_first(I), mention(I,target,_).
surface(I,object) :- surface_first(I).
default_needs(I,object,physical_object) :- spreads(I).
default_needs(I,tool,knife) :- spreads(I), not brushes(I).
default_needs(I,tool,pastry_brush) :- brushes(I), isa(_,pastry_brush).
default_needs(I,tool,spoon) :- brushes(I), not isa(_,pastry_brush).
pre(I,held(tool)) :- spreads(I).
pre(I,accessible(R)) :- stuff(I,R).
pre(I,accessible(R)) :- surface(I,R).
effect(I,on(S,T)) :- stuff(I,S), surface(I,T).
effect(I,state(S,spread)) :- stuff(I,S).
effect(I,state(T,coated)) :- surface(I,T), role(I,T,O), isa(O,food).
duration(I,6) :- spreads(I).
% the knife or brush: only its means (another instruction that shares no more keeps no order with it)
instrument(I,tool) :- spreads(I).
