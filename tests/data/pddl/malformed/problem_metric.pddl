(define (problem p) (:domain g)
  (:metric minimize (total-cost)))