(define (domain d) (:predicates (p) (q))
 (:action a :precondition (or (p) (q))))