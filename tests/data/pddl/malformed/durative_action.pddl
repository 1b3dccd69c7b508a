(define (domain d)
  (:durative-action a :duration (= ?duration 1)))