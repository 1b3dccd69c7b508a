(define (domain d)
  (:types block)
  (:predicates (on ?x - blok))
)