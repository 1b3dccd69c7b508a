(define (domain d))
(extra)