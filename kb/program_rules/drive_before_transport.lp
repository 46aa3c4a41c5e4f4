% Rule drive_before_transport (seed 002, IV.C, mandatory): a mobile robot drives to the target before
% it carries the object there, not after.  The EO mapping of a mobile target begins a place's
% approach with a drive (approach@place), which is right for a place on its own; in a manipulation
% segment (pick, transport, place) the transport's arm moves come first, so the arm would reach for
% the target from where it picked the object, then fold and drive.
%   P (pattern):   a drive leaf D that begins the approach of a place P, and a transport T beside P in
%                  its segment (a segment picks, transports, then places: T comes before P)
%   I (ingress):   D
%   C (condition): true
%   A (action):    remove D; add a drive to D's target as the first node of T, reading D's pose slot
% Reads: command/2, parent/2, kind/2, param/3 (the preliminary program: removal rules read only it).
% Defines: rule/2, activated/2, remove/2, insert/5, new_command/2, new_kind/2, new_param/3,
%   new_reads/3.
rule(drive_before_transport, mandatory).

late_drive(D, T) :- command(D, drive), parent(D, A), kind(A, approach), parent(A, P), kind(P, place),
                    parent(P, S), parent(T, S), kind(T, transport).

activated(drive_before_transport, D) :- late_drive(D, _).
remove(drive_before_transport, D) :- activated(drive_before_transport, D).

insert(drive_before_transport, drive_first(D), first, T, 5) :- late_drive(D, T).
new_command(drive_first(D), drive) :- late_drive(D, _).
new_kind(drive_first(D), drive) :- late_drive(D, _).
new_param(drive_first(D), to, V) :- late_drive(D, _), param(D, to, V).
new_reads(drive_first(D), to, pose(V)) :- late_drive(D, _), param(D, to, V).
