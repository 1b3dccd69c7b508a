(define (problem p) (:domain g)
  (:objects a - ball r - room)
  (:init (at a r) (robby a)))