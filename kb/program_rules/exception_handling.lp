% Rule exception_handling (seed 002, IV.C, mandatory): feedback and a safe termination for every
% node with a non-nil precondition; the inverse of the node's precondition guards the handler.
%   P (pattern):   a node N with a precondition (mapped from the macro operator, or added by
%                  another rule: a localisation needs the object to be visible)
%   I (ingress):   N
%   C (condition): true
%   A (action):    add a further candidate handler(N) to N's seat, an inner node guarded by the
%                  inverse of N's precondition, with two leaves: say "cannot ..." and stop
% Reads: tpre/1.  Consumes localise_before_grasp's output (its localise leaves have preconditions).
% Defines: rule/2, depends_on/2, activated/2, insert/5, new_inner/1, new_kind/2, new_guard/2,
%   new_command/2, new_text/3.
rule(exception_handling, mandatory).
depends_on(exception_handling, localise_before_grasp).

activated(exception_handling, N) :- tpre(N).

insert(exception_handling, handler(N), alternative, N, 90) :- activated(exception_handling, N).
new_inner(handler(N)) :- activated(exception_handling, N).
new_kind(handler(N), handler) :- activated(exception_handling, N).
new_guard(handler(N), N) :- activated(exception_handling, N).

% feedback to the user, then a safe termination
insert(exception_handling, feedback(N), under, handler(N), 1) :- activated(exception_handling, N).
new_command(feedback(N), say) :- activated(exception_handling, N).
new_kind(feedback(N), say) :- activated(exception_handling, N).
new_text(feedback(N), "cannot", N) :- activated(exception_handling, N).
insert(exception_handling, terminate(N), under, handler(N), 2) :- activated(exception_handling, N).
new_command(terminate(N), stop) :- activated(exception_handling, N).
new_kind(terminate(N), stop) :- activated(exception_handling, N).
