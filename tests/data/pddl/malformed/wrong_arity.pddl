(define (domain d)
  (:predicates (on ?x ?y))
  (:action a :parameters (?x)
    :effect (and (on ?x))))