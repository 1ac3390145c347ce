; A miconic-like elevator: stopping at a floor boards the waiting and lets the riders out
; (conditional effects), moving is one action with a disjunctive precondition.
(define (domain elevator)
  (:requirements :adl :typing)
  (:types passenger floor)
  (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)
               (above ?f1 ?f2 - floor) (boarded ?p - passenger) (served ?p - passenger) (lift-at ?f - floor))
  (:action stop
    :parameters (?f - floor)
    :precondition (lift-at ?f)
    :effect (forall (?p - passenger)
              (and (when (and (boarded ?p) (destin ?p ?f)) (and (not (boarded ?p)) (served ?p)))
                   (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))
  (:action move
    :parameters (?f1 ?f2 - floor)
    :precondition (and (lift-at ?f1) (or (above ?f1 ?f2) (above ?f2 ?f1)))
    :effect (and (lift-at ?f2) (not (lift-at ?f1)))))
;;--problem--
(define (problem el3)
  (:domain elevator)
  (:objects f0 f1 f2 f3 - floor p0 p1 p2 - passenger)
  (:init (above f0 f1) (above f0 f2) (above f0 f3) (above f1 f2) (above f1 f3) (above f2 f3)
         (origin p0 f1) (destin p0 f3) (origin p1 f3) (destin p1 f0) (origin p2 f2) (destin p2 f1)
         (lift-at f0))
  (:goal (forall (?p - passenger) (served ?p))))
