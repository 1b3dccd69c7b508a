(define (problem p) (:domain g)
  (:objects a - ball r - room)
  (:goal (and (at r r))))