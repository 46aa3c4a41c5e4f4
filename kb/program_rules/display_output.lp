% Rule display_output (seed 002, IV.C, convenience): visual feedback of the robot's current
% activity on its display, for high-level nodes.
%   P (pattern):   the macro operator's root, or a node N mapped from it whose kind K is in the target's
%                  setting display_for
%   I (ingress):   N
%   C (condition): true
%   A (action):    add display(N's name) before N, commenting N
% Reads: tmo/1, tkind/2, setting/2, mo_root/1.
% Defines: rule/2, activated/2, insert/5, new_command/2, new_kind/2, new_text/3, new_topic/2.
rule(display_output, convenience).

activated(display_output, N) :- tmo(N), tkind(N, K), setting(display_for, K).
activated(display_output, N) :- mo_root(N).
insert(display_output, show(N), before, N, 41) :- activated(display_output, N).
new_command(show(N), display) :- activated(display_output, N).
new_kind(show(N), display) :- activated(display_output, N).
new_text(show(N), "doing", N) :- activated(display_output, N).
new_topic(show(N), N) :- activated(display_output, N).
