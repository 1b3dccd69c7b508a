(define (domain d) (:predicates (p ?x))
 (:action a :precondition (and (exists (?x) (p ?x)))))