(define (domain d) (:predicates (p))
 (:action a :effect (and (p)
   (increase (total-cost) 1))))