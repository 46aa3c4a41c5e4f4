% Rule speech_comments (seed 002, IV.C, convenience): speech comments for high-level nodes.
%   P (pattern):   the macro operator's root, or a node N mapped from it whose kind K is annotated with speech
%                  (the target's setting speech_for)
%   I (ingress):   N
%   C (condition): true
%   A (action):    add say("now" N's name) before N; it comments N (parallelisation runs it
%                  beside N)
% Reads: tmo/1, kind/2, setting/2, mo_root/1.  A node mapped from the macro operator (tmo/1: still in
% the tree) has the kind it was mapped with: kind/2 of the preliminary program, not tkind/2, so the
% rule reads no rule's output and stays out of the recursive part clingo grounds to a fixpoint
% (seed 002, VI.A: the mapping time).
% Defines: rule/2, activated/2, insert/5, new_command/2, new_kind/2, new_text/3, new_topic/2.
rule(speech_comments, convenience).

activated(speech_comments, N) :- tmo(N), kind(N, K), setting(speech_for, K).
activated(speech_comments, N) :- mo_root(N).
insert(speech_comments, say(N), before, N, 40) :- activated(speech_comments, N).
new_command(say(N), say) :- activated(speech_comments, N).
new_kind(say(N), say) :- activated(speech_comments, N).
new_text(say(N), "now", N) :- activated(speech_comments, N).
new_topic(say(N), N) :- activated(speech_comments, N).
