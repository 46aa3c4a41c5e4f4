% hand_sessions.lp -- one hand's tool sessions around one object, when no hand-over runs
% (reasoner/hand_bounds.py, case (a); seed 000, 3.3 and E-1).
%
% Only this hand can hold the tools of the text units below, so it does them all, in sessions: a
% session holds one tool, and between two sessions the hand lets go of one tool and takes up the
% next.  While it does that -- and while it works elsewhere -- the object (the cutting board)
% waits, unless the other hand brings something to it meanwhile.  Every plan without a hand-over
% has such sessions (merging two with the same tool and dropping empty ones only shortens its
% waits), so the least waits found here, added to the object's work, bound its makespan.
%
% Expects:
%   unit(U,T,D,B)          text unit U holds tool T for D seconds; B = 1 when it works on the object
%   before(U,V)            U comes no later than V (the text's order, closed)
%   filler(F,D)            D seconds of the object's work that the other hand can do
%   needs(F,U)             F brings what U works on, so it comes before U
%   take(T,D), let_go(T,D) least seconds to take up and to let go of tool T
%   sessions(N)            at most N sessions (one per unit)
%   hands_free             no hand may hold anything at the end
%   text_tail(X)           least seconds after the object's last unit (reasoner.bounds)
%   work(W)                the object's work (reasoner.bounds' ObjectLoad)
%   late(E)                of it, what this hand may do after its last unit above (not a filler)
%   hand_base(B), change(C) the hand's work in every plan less C per tool; C to take up and let go
%   limit(L)               the makespans to try
% No model under at_most(L): no plan without a hand-over ends by L.

tool(T) :- unit(_,T,_,_).
session(1..N) :- sessions(N).
used(1).
{ used(S) } :- session(S), S > 1.
:- used(S), S > 1, not used(S-1).
1 { holds(S,T) : tool(T) } 1 :- used(S).
:- holds(S,T), holds(S+1,T).
1 { in(U,S) : holds(S,T) } 1 :- unit(U,T,_,_).
:- used(S), not in(_,S).
:- before(U,V), in(U,S1), in(V,S2), S1 > S2.

on_object(S) :- in(U,S), unit(U,_,_,1).
last_used(S) :- used(S), not used(S+1).
% the hand between two sessions on the object: it lets go, works elsewhere, takes up again
gap(S1,S2) :- on_object(S1), on_object(S2), S1 < S2, not on_object(S) : session(S), S1 < S, S < S2.
between(S) :- gap(S1,S2), session(S), S1 < S, S < S2.
out(S,D) :- holds(S,T), let_go(T,D).
in_(S,D) :- holds(S,T), take(T,D).

% the other hand's work on the object: anywhere before the first session, or in a gap, once what
% it brings is needed only later, or -- when none of the hand's units needs it -- after the hand's
% last unit on the object.  A gap takes no more of it than it can use: the last filler may run
% past the hand's return, but by less than the longest filler (else it goes elsewhere).
free(F) :- filler(F,_), not needs(F,_).
1 { place(F,0) ; place(F,S2) : gap(_,S2) ; place(F,after) : free(F) } 1 :- filler(F,_).
:- place(F,S2), gap(_,S2), needs(F,U), in(U,S), S < S2.
longest(M) :- filler(_,_), M = #max{ D : filler(_,D) }.
:- gap(S1,S2), longest(M),
   #sum{ D,F : place(F,S2), filler(F,D) ; -D,out : out(S1,D) ; -D,in : in_(S2,D) ;
         -D,out,S : out(S,D), S1 < S, S < S2 ; -D,in,S : in_(S,D), S1 < S, S < S2 ;
         -D,U : in(U,S), unit(U,_,D,_), S1 < S, S < S2 } >= M.

% after the object's last session: the hand lets go and does the sessions left
last_object(L) :- on_object(L), not on_object(S) : session(S), S > L.
after_last(S) :- last_object(L), used(S), S > L.
tail_part(out,L,D) :- last_object(L), out(L,D), after_last(_).
tail_part(out,L,D) :- last_object(L), out(L,D), hands_free.
tail_part(in,S,D) :- after_last(S), in_(S,D).
tail_part(work,(U,S),D) :- after_last(S), in(U,S), unit(U,_,D,_).
tail_part(out,S,D) :- after_last(S), out(S,D), not last_used(S).
tail_part(out,S,D) :- after_last(S), out(S,D), hands_free.

% No plan of this shape ends by second L (the external at_most(L)) when the object's work and
% waits, and then what the hand still does, run past L (less the object's work that may come after
% the hand's last unit there: late/1, and the other hand's placed after); or the object's work, waits and text tail (reasoner.bounds'
% tail: the object's last unit is the text's); or the hand's own work with a change of tools for
% each session beyond one per tool (hand_base(B): the hand's work in every plan less one change
% per tool, each change at least C).
#external at_most(L) : limit(L).
:- at_most(L), work(W), late(E),
   #sum{ D,out,S1 : gap(S1,_), out(S1,D) ; D,in,S2 : gap(_,S2), in_(S2,D) ;
         D,mid_out,S : between(S), out(S,D) ; D,mid_in,S : between(S), in_(S,D) ;
         D,mid_work,U : between(S), in(U,S), unit(U,_,D,_) ;
         -D,fill,F : place(F,S2), gap(_,S2), filler(F,D) ; -D,after,F : place(F,after), filler(F,D) ;
         D,tail,K,S : tail_part(K,S,D) } > L - W + E.
:- at_most(L), work(W), text_tail(T),
   #sum{ D,out,S1 : gap(S1,_), out(S1,D) ; D,in,S2 : gap(_,S2), in_(S2,D) ;
         D,mid_out,S : between(S), out(S,D) ; D,mid_in,S : between(S), in_(S,D) ;
         D,mid_work,U : between(S), in(U,S), unit(U,_,D,_) ;
         -D,fill,F : place(F,S2), gap(_,S2), filler(F,D) } > L - W - T.
:- at_most(L), hand_base(B), #sum{ C,S : used(S), change(C) } > L - B.
#show holds/2.
#show place/2.
