% Rule drop_idle_moves (seed 002, IV.C, mandatory): remove arm moves shorter than the robot's
% position resolution (segmentation noise: the demonstrator's hand hardly moved).
%   P (pattern):   an arm-move leaf N of the preliminary program with its path length in mm
%   I (ingress):   N
%   C (condition): the length is below the target's setting min_move_mm, and a sibling move that
%                  stays exists (an inner node keeps at least one seat)
%   A (action):    remove N
% Reads: length_mm/2, parent/2, setting/2 (the preliminary program only: removal).
% Defines: rule/2, activated/2, remove/2.
rule(drop_idle_moves, mandatory).

idle(N) :- length_mm(N, L), setting(min_move_mm, M), L < M.  % length_mm/2: arm moves only
kept_sibling(N) :- idle(N), parent(N, P), parent(N2, P), N2 != N, not idle(N2).
activated(drop_idle_moves, N) :- idle(N), kept_sibling(N).
remove(drop_idle_moves, N) :- activated(drop_idle_moves, N).
