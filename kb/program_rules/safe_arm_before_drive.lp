% Rule safe_arm_before_drive (seed 002, IV.C, mandatory): move the arm into a safe position before
% driving to a different location.
%   P (pattern):   a drive leaf D (a mobile robot's EO mapping adds them)
%   I (ingress):   D
%   C (condition): true
%   A (action):    add, right before D, a move of every arm M of the robot to its safe pose
% Reads: tcommand/2, manipulator/3.
% Defines: rule/2, depends_on/2, activated/2, insert/5, new_command/2, new_kind/2, new_param/3, new_manipulator/2.
rule(safe_arm_before_drive, mandatory).
depends_on(safe_arm_before_drive, drive_before_transport).

activated(safe_arm_before_drive, D) :- tcommand(D, drive).

insert(safe_arm_before_drive, safe_arm(D, M), before, D, 30) :-
    activated(safe_arm_before_drive, D), manipulator(M, _, _).
new_command(safe_arm(D, M), move_arm) :- insert(safe_arm_before_drive, safe_arm(D, M), _, _, _).
new_kind(safe_arm(D, M), safe_pose) :- insert(safe_arm_before_drive, safe_arm(D, M), _, _, _).
new_manipulator(safe_arm(D, M), M) :- insert(safe_arm_before_drive, safe_arm(D, M), _, _, _).
new_param(safe_arm(D, M), goal, "safe") :- insert(safe_arm_before_drive, safe_arm(D, M), _, _, _).
new_param(safe_arm(D, M), motion, "free") :- insert(safe_arm_before_drive, safe_arm(D, M), _, _, _).
