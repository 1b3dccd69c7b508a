; Oracle domain of the hanoi task: its minimal predicates and actions (hand-written).
(define (domain hanoi)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on ?x - item ?y - object) (clear ?x - object) (smaller ?x - item ?y - object))
  (:action move
    :parameters (?d - disc ?from - object ?to - object)
    :precondition (and (on ?d ?from) (clear ?d) (clear ?to) (smaller ?d ?to))
    :effect (and (on ?d ?to) (clear ?from) (not (on ?d ?from)) (not (clear ?to))))
)
