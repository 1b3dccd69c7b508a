(define (domain d)
  (:functions (total-cost)))