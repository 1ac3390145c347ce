# A blocking object: a heavy box stands on the target spot, and green sits on red. The goal is
# red on the target with green on top. The box cannot be picked up, only pushed to a free
# place with an empty hand, and it has to go before red can be placed; green has to come off
# red before red can be picked up.
domain: blocking
types:
  brick: [red, green]
  box: [crate]
  thing: [brick, box]
  place: [target, table1, table2, table3]
  support: [brick, place]
predicates:
  on: [thing, support]
  clear: [support]
  holding: [brick]
  hand_empty: []
actions:
  pick:
    params: {x: brick, s: support}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [holding(x), clear(s)]
    del: [hand_empty, on(x, s)]
  place:
    params: {x: brick, s: support}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
  push:                          # slide the box along the table to a free place
    params: {b: box, from: place, to: place}
    pre: [hand_empty, on(b, from), clear(to)]
    add: [on(b, to), clear(from)]
    del: [on(b, from), clear(to)]
init: [hand_empty, on(crate, target), on(red, table1), on(green, red), clear(green), clear(table2), clear(table3)]
goal: [on(red, target), on(green, red)]
