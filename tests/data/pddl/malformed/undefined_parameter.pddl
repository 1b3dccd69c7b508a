(define (domain d) (:predicates (p ?x))
 (:action a :parameters (?x ?y)
  :precondition (and (p ?x) (not (p ?z)))))