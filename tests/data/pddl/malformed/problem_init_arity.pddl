(define (problem p) (:domain g) (:objects r - room)
  (:init (robby r r)))