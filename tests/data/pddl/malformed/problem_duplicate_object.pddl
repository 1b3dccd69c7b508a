(define (problem p) (:domain g)
  (:objects a b - ball a - room))