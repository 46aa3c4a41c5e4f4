% Main motion Sift ("sift the flour into the bowl", "sift together the flour and the cocoa"): the dry
% ingredients go through a sieve into the bowl, as a Place puts them there (place.lp): into the
% container the text names, else into one the planner chooses.
% Roles: object, object2 ... (what is sifted), target (where it goes).
main_motion(sift).
realised_as(I,place) :- instruction(I,sift).
