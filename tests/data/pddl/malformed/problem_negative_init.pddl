(define (problem p) (:domain g) (:objects r - room)
  (:init (not (robby r))))