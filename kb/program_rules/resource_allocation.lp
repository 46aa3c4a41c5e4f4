% Rule resource_allocation (seed 002, IV.C, mandatory): allocate physical components before their
% use and release them afterwards, so that parallel actions never collide in the robot.
%   P (pattern):   a scope S (a manipulation segment, or the macro operator's root when it is a
%                  single operation such as an approach) whose leaves use exclusive components;
%                  or a leaf using one outside every scope; and the program's root
%   I (ingress):   S (or that leaf; or the root)
%   C (condition): some exclusive component is used below S, also by leaves other rules added
%                  (uses_output/2 names those leaves: only a node another rule added is its output)
%   A (action):    allocate(components) before S and release(components) after it; as the first
%                  leaf of every compiled program, the global switch that turns automatic resource
%                  locking off
% Reads: tparent/2, tuses/2, tleaf/1, exclusive/1, kind/2, root/1, mo_root/1, origin/2.
% Defines: rule/2, depends_on/2, activated/2, uses_output/2, insert/5, new_command/2, new_kind/2,
%   new_param/3.
rule(resource_allocation, mandatory).
depends_on(resource_allocation, open_hand_before_grasp).
depends_on(resource_allocation, localise_before_grasp).
depends_on(resource_allocation, safe_arm_before_drive).
depends_on(resource_allocation, drive_before_transport).
depends_on(resource_allocation, exception_handling).

% the global switch
activated(resource_allocation, R) :- root(R).
insert(resource_allocation, locking(R), first, R, 0) :- root(R).
new_command(locking(R), locking) :- root(R).
new_kind(locking(R), locking) :- root(R).
new_param(locking(R), automatic, "off") :- root(R).

% scopes of allocation
composite(S) :- kind(S, task).
composite(S) :- kind(S, branch).
composite(S) :- kind(S, ordering).
scope(S) :- kind(S, segment).
scope(S) :- mo_root(S), not composite(S).
scope_of(N, S) :- tparent(N, S), scope(S).
scope_of(N, S) :- tparent(N, P), scope_of(P, S), not scope(P).
needs(S, R) :- scope_of(N, S), tuses(N, R), exclusive(R).
uses_output(resource_allocation, N) :- origin(N, _), scope_of(N, _), tuses(N, R), exclusive(R).

activated(resource_allocation, S) :- needs(S, _).
insert(resource_allocation, allocate(S), before, S, 10) :- needs(S, _).
insert(resource_allocation, free(S), after, S, 10) :- needs(S, _).

% a use outside every scope is allocated on its own
outside(N) :- tparent(N, P), root(P), not scope(N).
outside(N) :- tparent(N, P), outside(P), not scope(N).
single(N) :- outside(N), tleaf(N), tuses(N, R), exclusive(R).
activated(resource_allocation, N) :- single(N).
insert(resource_allocation, allocate(N), before, N, 10) :- single(N).
insert(resource_allocation, free(N), after, N, 10) :- single(N).
needs(N, R) :- single(N), tuses(N, R), exclusive(R).

new_command(allocate(S), allocate) :- needs(S, _).
new_kind(allocate(S), allocate) :- needs(S, _).
new_param(allocate(S), resource, R) :- needs(S, R).
new_command(free(S), release) :- needs(S, _).
new_kind(free(S), release) :- needs(S, _).
new_param(free(S), resource, R) :- needs(S, R).
