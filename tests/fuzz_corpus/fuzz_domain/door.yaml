# Not about bricks: a robot in the hall must fetch a cup from the kitchen, and the kitchen door
# is closed. It has to open the door before it can move through it, and it needs a free hand to
# open a door or grab something.
domain: door
types:
  room: [hall, kitchen]
  door: [kitchen_door]
  item: [cup]
predicates:
  at: [room]                      # where the robot is
  connects: [door, room, room]    # connects(d, r, q): through d one gets from r to q
  open: [door]
  closed: [door]
  item_in: [item, room]
  carrying: [item]
  hand_free: []
actions:
  open_door:
    params: {d: door, r: room, q: room}
    pre: [at(r), connects(d, r, q), closed(d), hand_free]
    add: [open(d)]
    del: [closed(d)]
    duration: 3
  close_door:
    params: {d: door, r: room, q: room}
    pre: [at(r), connects(d, r, q), open(d), hand_free]
    add: [closed(d)]
    del: [open(d)]
    duration: 3
  move:
    params: {r: room, q: room, d: door}
    pre: [at(r), connects(d, r, q), open(d)]
    add: [at(q)]
    del: [at(r)]
    duration: 5
  grab:
    params: {i: item, r: room}
    pre: [at(r), item_in(i, r), hand_free]
    add: [carrying(i)]
    del: [item_in(i, r), hand_free]
  drop:
    params: {i: item, r: room}
    pre: [at(r), carrying(i)]
    add: [item_in(i, r), hand_free]
    del: [carrying(i)]
init: [at(hall), connects(kitchen_door, hall, kitchen), connects(kitchen_door, kitchen, hall),
       closed(kitchen_door), item_in(cup, kitchen), hand_free]
goal: [item_in(cup, hall)]
