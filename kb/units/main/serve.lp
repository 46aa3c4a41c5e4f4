% Main motion Serve ("serve the chicken on a plate", "serve the soup in bowls"): what is served is put
% on or into the dish the text names -- carried out as a Place (place.lp), or a Pour (pour.lp) for a
% liquid.  Roles: object (what is served; "serve it": the product of the step before), target (the dish).
% With no dish named ("serve immediately", "serve warm") the hands have nothing to do: no unit does it.
main_motion(serve).
realised_as(I,place) :- instruction(I,serve), mention(I,target,_), not mention_isa(I,object,liquid).
realised_as(I,pour) :- instruction(I,serve), mention(I,target,_), mention_isa(I,object,liquid).
