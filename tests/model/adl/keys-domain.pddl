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
