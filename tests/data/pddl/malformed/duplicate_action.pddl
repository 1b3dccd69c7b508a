(define (domain d) (:predicates (p))
 (:action pick :effect (p))
 (:action pick :effect (p)))