(define (domain d) (:constants k) (:predicates (p ?x))
 (:action a :effect (p kk)))