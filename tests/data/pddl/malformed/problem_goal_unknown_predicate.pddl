(define (problem p) (:domain g)
  (:goal (not (holding a))))