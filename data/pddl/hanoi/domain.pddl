; Tower of Hanoi: a disc moves onto a peg or onto a larger disc. Typed with a hierarchy:
; discs and pegs are both places a disc can sit on.
(define (domain hanoi)
  (:requirements :strips :typing)
  (:types place - object disc peg - place)
  (:predicates (on ?d - disc ?p - place) (clear ?p - place) (smaller ?d - disc ?p - place))
  (:action move
    :parameters (?d - disc ?from - place ?to - place)
    :precondition (and (on ?d ?from) (clear ?d) (clear ?to) (smaller ?d ?to))
    :effect (and (on ?d ?to) (clear ?from) (not (on ?d ?from)) (not (clear ?to)))))
