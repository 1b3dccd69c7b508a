(define (problem p) (:domain g)
 (:goal (forall (?b - ball) (at ?b r))))