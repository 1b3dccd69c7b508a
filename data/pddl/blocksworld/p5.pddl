; Five blocks: a tower e-d-c-b-a (a on the table) to be rebuilt as a-b-c-d-e.
(define (problem blocks-5)
  (:domain blocksworld)
  (:objects a b c d e - block)
  (:init (handempty) (ontable a) (on b a) (on c b) (on d c) (on e d) (clear e))
  (:goal (and (on a b) (on b c) (on c d) (on d e))))
