% Sub-motion PickAndPlace (seed 000, Table 2, Fig. 6): a free hand picks an object up where it is
% and puts it down at a place of the table or on/in a container.
%   pick_and_place(O,X,H)   hand H moves object O to X (a place, or an object to put it on/in)
% Defines: movable(O) -- foods, tools and containers are moved by hand, and so is what stands loose
% on the table: a seasoning (a bunch of parsley), or a liquid whose vessel the scene does not name
% (FOON's water from the faucet).  A liquid in a container, and what starts in a shaker, are poured.
% Generated only where some unit needs O at X (wanted/1 from the planning encoding).
movable(O) :- isa(O,food), not isa(O,liquid).
movable(O) :- isa(O,tool).
movable(O) :- isa(O,container).
movable(O) :- isa(O,seasoning), origin(O,P), place(P).
movable(O) :- isa(O,liquid), origin(O,P), place(P).

pp_target(O,X) :- wanted(at(O,X)), object(X), movable(O), O != X.
pp_target(O,P) :- wanted(at_type(O,PT)), place_type(P,PT), movable(O).
pp_target(O,P) :- wanted(accessible(O)), place_type(P,work_space), movable(O).
% what is in or on a container travels with it: to bring sauce on the ribs to the grill, move the ribs
holder(C,O) :- init(at(O,C)), object(C).
holder(C,O) :- add(_,at(O,C)), object(C).
pp_target(C,P) :- wanted(at_type(O,PT)), holder(C,O), movable(C), place_type(P,PT), not movable(O).
pp_target(C,P) :- wanted(accessible(O)), holder(C,O), movable(C), place_type(P,work_space), not movable(O).

action(pick_and_place(O,X,H)) :- pp_target(O,X), hand(H).
motion(pick_and_place(O,X,H),pick_and_place) :- action(pick_and_place(O,X,H)).
acting(pick_and_place(O,X,H),H) :- action(pick_and_place(O,X,H)).
pre(pick_and_place(O,X,H),free(H)) :- action(pick_and_place(O,X,H)).
pre(pick_and_place(O,X,H),loose(O)) :- action(pick_and_place(O,X,H)).
% a container is set out before anything is put on or in it (the board goes to the work space first)
pre(pick_and_place(O,X,H),accessible(X)) :- action(pick_and_place(O,X,H)), object(X).
add(pick_and_place(O,X,H),at(O,X)) :- action(pick_and_place(O,X,H)).
uses(pick_and_place(O,X,H),O) :- action(pick_and_place(O,X,H)).
uses(pick_and_place(O,X,H),X) :- action(pick_and_place(O,X,H)), object(X).
duration(pick_and_place(O,X,H),4) :- action(pick_and_place(O,X,H)).
prepares(pick_and_place(O,X,H),O) :- action(pick_and_place(O,X,H)).
