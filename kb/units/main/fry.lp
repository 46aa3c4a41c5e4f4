% Main motion Fry: frying in a pan is done as stir-frying (seed 000, 4.2: "fry pork" is carried out
% by the stir-fry unit, one hand holding the pan and the other stirring).  See stir_fry.lp.
main_motion(fry).
realised_as(I,stir_fry) :- instruction(I,fry).
