; Blocksworld with four operators, untyped, in the style of the IPC-2000 track: parameters may
; coincide (stack ?x ?x is grounded but never applicable: (holding ?x) and (clear ?x) exclude
; each other).
(define (domain blocksworld)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up
    :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down
    :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack
    :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
;;--problem--
; The Sussman anomaly with a fourth block: c sits on a, b and d on the table; build d-a-b-c.
(define (problem sussman-4)
  (:domain blocksworld)
  (:objects a b c d)
  (:init (clear c) (on c a) (ontable a) (clear b) (ontable b) (clear d) (ontable d) (handempty))
  (:goal (and (on c b) (on b a) (on a d))))
