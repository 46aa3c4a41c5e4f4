% Rule display_output (seed 002, IV.C, convenience): visual feedback of the robot's current
% activity on its display, for high-level nodes.
%   P (pattern):   the macro operator's root, or a node N mapped from it whose kind K is in the target's
%                  setting display_for
%   I (ingress):   N
%   C (condition): true
%   A (action):    add display(N's name) before N, commenting N
% Reads: tmo/1, kind/2, setting/2, mo_root/1.  A node mapped from the macro operator (tmo/1: still in
% the tree) has the kind it was mapped with: kind/2 of the preliminary program, not tkind/2, so the
% rule reads no rule's output and stays out of the recursive part clingo grounds to a fixpoint
% (seed 002, VI.A: the mapping time).
% Defines: rule/2, activated/2, insert/5, new_command/2, new_kind/2, new_text/3, new_topic/2.
rule(display_output, convenience).

activated(display_output, N) :- tmo(N), kind(N, K), setting(display_for, K).
activated(display_output, N) :- mo_root(N).
insert(display_output, show(N), before, N, 41) :- activated(display_output, N).
new_command(show(N), display) :- activated(display_output, N).
new_kind(show(N), display) :- activated(display_output, N).
new_text(show(N), "doing", N) :- activated(display_output, N).
new_topic(show(N), N) :- activated(display_output, N).
