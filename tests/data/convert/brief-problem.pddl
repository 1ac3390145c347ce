(define (problem brief-p) (:domain brief)
 (:objects home office - loc p1 p2 dict - obj)
 (:init (bat home) (at p1 home) (at p2 home) (at dict home))
 (:goal (and (at p1 office) (at p2 office) (at dict home) (bat home) (not (in p1)))))
