(define (domain d x)
)