(define (problem p)
  (:domain gripper))