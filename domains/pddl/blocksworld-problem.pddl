; The Sussman anomaly with a fourth block: c sits on a, b and d on the table; build d-a-b-c.
(define (problem sussman-4)
  (:domain blocksworld)
  (:objects a b c d)
  (:init (clear c) (on c a) (ontable a) (clear b) (ontable b) (clear d) (ontable d) (handempty))
  (:goal (and (on c b) (on b a) (on a d))))
