; A briefcase world: moving the case moves everything in it (forall + when).
(define (domain briefcase)
  (:requirements :adl :typing)
  (:types portable location)
  (:predicates (at ?y - portable ?x - location) (in ?x - portable) (is-at ?x - location))
  (:action move
    :parameters (?m ?l - location)
    :precondition (and (is-at ?m) (not (= ?m ?l)))
    :effect (and (is-at ?l) (not (is-at ?m))
                 (forall (?x - portable) (when (in ?x) (and (at ?x ?l) (not (at ?x ?m)))))))
  (:action take-out
    :parameters (?x - portable)
    :precondition (in ?x)
    :effect (not (in ?x)))
  (:action put-in
    :parameters (?x - portable ?l - location)
    :precondition (and (not (in ?x)) (at ?x ?l) (is-at ?l))
    :effect (in ?x)))
;;--problem--
(define (problem bc3)
  (:domain briefcase)
  (:objects home office shop - location dict paper pen - portable)
  (:init (is-at home) (at dict home) (at paper home) (at pen office))
  (:goal (and (at dict office) (at paper shop) (at pen home) (forall (?x - portable) (not (in ?x)))
              (is-at home))))
