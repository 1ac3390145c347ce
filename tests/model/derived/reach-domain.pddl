; Derived predicates: which nodes the start reaches over open edges (a transitive closure), and
; one stratum above it, the nodes it does not reach. Opening an edge needs its tail reached.
(define (domain reach)
  (:requirements :strips :typing :negative-preconditions :derived-predicates)
  (:types node)
  (:predicates (start ?x - node) (edge ?x ?y - node) (open ?x ?y - node) (sealed ?x - node)
               (reachable ?x - node) (cut-off ?x - node))
  (:derived (reachable ?x - node)
    (or (start ?x)
        (exists (?y - node) (and (reachable ?y) (edge ?y ?x) (open ?y ?x)))))
  (:derived (cut-off ?x - node) (not (reachable ?x)))
  (:action open-edge
    :parameters (?x ?y - node)
    :precondition (and (edge ?x ?y) (reachable ?x) (not (open ?x ?y)))
    :effect (open ?x ?y))
  (:action seal
    :parameters (?x - node)
    :precondition (cut-off ?x)
    :effect (sealed ?x)))
