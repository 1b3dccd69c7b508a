(define (domain d) (:predicates (p))
  (:derived (p) (p)))