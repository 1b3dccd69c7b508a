; A corridor hall-c1-c2-c3 with c2 lit; light c1 and c3, turn c2 off, come back to the hall.
(define (problem switches-4)
  (:domain switches)
  (:objects c1 c2 c3 - cell)
  (:init (at hall) (lit c2)
         (adjacent hall c1) (adjacent c1 hall) (adjacent c1 c2) (adjacent c2 c1)
         (adjacent c2 c3) (adjacent c3 c2))
  (:goal (and (lit c1) (lit c3) (not (lit c2)) (at hall))))
