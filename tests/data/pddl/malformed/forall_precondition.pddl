(define (domain d) (:predicates (p ?x))
 (:action a :precondition (forall (?x) (p ?x))))