(define (problem p) (:domain g)
  (:objects r1 - room b1 - ball)
  (:init (robby x)))