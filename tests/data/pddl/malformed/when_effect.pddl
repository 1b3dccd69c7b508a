(define (domain d) (:predicates (p) (q))
 (:action a :effect (and (p) (when (p) (q)))))