% timing.lp -- the two-hand schedule in seconds, in difference logic (clingo-dl; seed 000, 3.3).
%
% Steps order units only where they must be ordered: two units that share an object or a hand
% run one after the other, in step order; all others may run at the same time, one on each hand.
%
% Expects: occ(A,T), duration(A,D), used(R,T) from planning.lp; key(A,K) from the driver;
%   ready(R,V) (optional): resource R (object or hand) is busy until second V.
% Defines (difference-logic variables):
%   s(T), e(T)        start and end, in seconds, of the unit of step T
%   makespan          the end of the last unit
% Symmetry: two neighbouring steps that touch nothing in common may be swapped without changing
% the schedule; only the order with the smaller key first is kept.

% What the search reports of each model (the rest is read once, for the best plan):
#show occ/2.
#show used/2.

#program step(t).
#show step_duration(t,D) : occ(A,t), duration(A,D).
&diff{ 0 - s(t) } <= 0 :- busy(t).
% a resource still busy from earlier work (a plan built stage by stage) is free from time V on
&diff{ 0 - s(t) } <= -V :- used(R,t), ready(R,V).
&diff{ s(t) - e(t) } <= -D :- occ(A,t), duration(A,D).
&diff{ e(t) - s(t) } <= D :- occ(A,t), duration(A,D).
&diff{ e(t) - makespan } <= 0 :- busy(t).
&diff{ e(T) - s(t) } <= 0 :- used(R,T), used(R,t), T < t.

shares(t-1) :- used(R,t-1), used(R,t), t > 1.
keyed(t,K) :- occ(A,t), key(A,K).
&diff{ kv(t) - 0 } <= K :- keyed(t,K).
&diff{ 0 - kv(t) } <= -K :- keyed(t,K).
&diff{ kv(t-1) - kv(t) } <= -1 :- busy(t), t > 1, not shares(t-1).

#program bound(b).
#external bounded(b).
&diff{ makespan - 0 } <= b :- bounded(b).
