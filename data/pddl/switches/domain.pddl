; Switches: a robot walks a corridor of cells and turns lights on or off. Uses negative
; preconditions (a light is switched on only when off; a blocked cell cannot be entered) and
; equality (no move onto the same cell, no pairing a switch with itself).
(define (domain switches)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types cell)
  (:constants hall - cell)
  (:predicates (at ?c - cell) (adjacent ?a - cell ?b - cell) (lit ?c - cell) (blocked ?c - cell)
               (linked ?a - cell ?b - cell))
  (:action move
    :parameters (?from - cell ?to - cell)
    :precondition (and (at ?from) (adjacent ?from ?to) (not (= ?from ?to)) (not (blocked ?to)))
    :effect (and (at ?to) (not (at ?from))))
  (:action switch-on
    :parameters (?c - cell)
    :precondition (and (at ?c) (not (lit ?c)))
    :effect (lit ?c))
  (:action switch-off
    :parameters (?c - cell)
    :precondition (and (at ?c) (lit ?c))
    :effect (not (lit ?c)))
  ; Switching a linked pair from the hall toggles both cells at once.
  (:action switch-pair
    :parameters (?a - cell ?b - cell)
    :precondition (and (at hall) (linked ?a ?b) (not (= ?a ?b)) (not (lit ?a)) (not (lit ?b)))
    :effect (and (lit ?a) (lit ?b))))
