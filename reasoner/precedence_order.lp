% Choosing an execution order of a task precedence graph (seed 001, section V.B, Table II).
%
% Expects (facts written by reasoner.precedence.choose_order):
%   node(N)          N is a node (a manipulation segment) of the precedence graph
%   prec(A,B)        A must be done before B (the graph's transitively reduced edges)
%   instance(I,N)    I is a demonstrated instance of node N
%   before(I,M)      in I's demonstration, node M was completed before I started
%   nbefore(I,K)     K nodes were completed before I started
%   cost(I,C)        integer cost of imitating I: its duration in ms, or its hand path in mm
% Constants:
%   criterion        alternatives | time | path  (what the order is optimised for)
% Defines (shown):
%   at(N,P)          node N is executed at step P (1..n)
%   use(I)           instance I is the one imitated for its node
%   fits(I)          instance I fits its step: the nodes before it are exactly those it was
%                    demonstrated after (the paper's "x | (...)" row matches the execution column)

#const criterion = alternatives.

step(1..K) :- K = #count { N : node(N) }.

% guess an order: a bijection of nodes and steps
1 { at(N,P) : step(P) } 1 :- node(N).
1 { at(N,P) : node(N) } 1 :- step(P).

% check the precedences
:- prec(A,B), at(A,PA), at(B,PB), PA >= PB.

% an instance is late when something it was demonstrated after comes at or after its step
late(I) :- instance(I,N), at(N,P), before(I,M), at(M,Q), Q >= P.
% it fits when all of its (P-1) predecessors come before it (then the two sets are equal)
fits(I) :- instance(I,N), at(N,P), nbefore(I,P-1), not late(I).

% choose the demonstrated instance to imitate for every node
1 { use(I) : instance(I,N) } 1 :- node(N).
unfit(I) :- use(I), not fits(I).

% optimise: alternatives first (for that criterion), then imitating fitting instances, then cost
#maximize { 1@3,I : fits(I), criterion = alternatives }.
#minimize { 1@2,I : unfit(I) }.
#minimize { C@1,I : use(I), cost(I,C) }.

#show at/2.
#show use/1.
#show fits/1.
