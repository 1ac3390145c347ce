; The well-formed pair each bad file of this corpus is read with (a bad domain with
; good-problem.pddl, a bad problem_*.pddl with good-domain.pddl).
(define (domain bw)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x ?y - block) (ontable ?x - block) (clear ?x - block) (holding ?x - block)
               (handempty))
  (:action pickup
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (holding ?x) (not (clear ?x)) (not (ontable ?x)) (not (handempty))))
  (:action stack
    :parameters (?x ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (when (clear ?y) (on ?x ?y)) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?y)))))
;;--problem--
(define (problem two)
  (:domain bw)
  (:objects a b - block)
  (:init (ontable a) (ontable b) (clear a) (clear b) (handempty))
  (:goal (on a b)))
