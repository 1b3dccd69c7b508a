(define (domain d) (:predicates (p) (q))
 (:action a :precondition (imply (p) (q))))