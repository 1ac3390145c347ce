; a above d, not directly: a tower of at least three.
(define (problem tower-4)
  (:domain tower)
  (:objects a b c d - block)
  (:init (ontable a) (ontable b) (on c a) (ontable d) (clear b) (clear c) (clear d) (handempty))
  (:goal (and (above a d) (not (on a d)) (above c b))))
