(define (problem p) (:domain g)
  (:init (= (total-cost) 0)))