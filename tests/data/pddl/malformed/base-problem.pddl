(define (problem p) (:domain g) (:objects r1 r2 - room b1 - ball)
 (:init (robby r1) (at b1 r1)) (:goal (robby r2)))
