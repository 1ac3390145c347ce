; The problem names another domain than the one it is read with: Fast Downward refuses it.
(define (problem two)
  (:domain bw-typo)
  (:objects a b - block)
  (:init (ontable a) (ontable b) (clear a) (clear b) (handempty))
  (:goal (on a b)))
