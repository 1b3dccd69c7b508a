(define (domain d) (:predicates (p))
 (:action a :precondition (not (and (p)))))