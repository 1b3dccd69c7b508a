(define (domain d)
  (:predicates (on ?x ?y))
  (:action a :parameters (?x)
    :precondition (foo ?x)))