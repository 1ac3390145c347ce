; Doors that open with any key of their colour (exists in a precondition), a goal that some
; room is lit and every door is open or broken (exists, or, imply in the goal).
(define (domain keys)
  (:requirements :adl :typing)
  (:types key door room colour)
  (:predicates (holding ?k - key) (key-colour ?k - key ?c - colour) (door-colour ?d - door ?c - colour)
               (open ?d - door) (broken ?d - door) (lit ?r - room) (leads ?d - door ?r - room) (key-at ?k - key))
  (:action pick
    :parameters (?k - key)
    :precondition (key-at ?k)
    :effect (and (holding ?k) (not (key-at ?k))))
  (:action unlock
    :parameters (?d - door)
    :precondition (exists (?k - key ?c - colour) (and (holding ?k) (key-colour ?k ?c) (door-colour ?d ?c)))
    :effect (open ?d))
  (:action switch-on
    :parameters (?r - room)
    :precondition (exists (?d - door) (and (leads ?d ?r) (open ?d)))
    :effect (lit ?r)))
;;--problem--
(define (problem k2)
  (:domain keys)
  (:objects red blue - colour k1 k2 - key d1 d2 d3 - door hall cellar - room)
  (:init (key-at k1) (key-at k2) (key-colour k1 red) (key-colour k2 blue)
         (door-colour d1 red) (door-colour d2 blue) (door-colour d3 red) (broken d3)
         (leads d2 cellar) (leads d1 hall))
  (:goal (and (exists (?r - room) (lit ?r))
              (forall (?d - door) (or (open ?d) (broken ?d)))
              (imply (lit hall) (lit cellar)))))
