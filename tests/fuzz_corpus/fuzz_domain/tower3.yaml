# The thesis task: three Duplo-like bricks stacked red, green, blue on the target spot, each upper
# brick pressed so its studs merge with the brick below.
domain: tower3
types:
  brick: [red, green, blue]
  place: [table, target]     # table: anywhere on the table; target: the spot the tower stands on
  support: [brick, place]
predicates:
  on: [brick, support]
  clear: [support]
  holding: [brick]
  hand_empty: []
  pressed: [brick]           # studs merged with the brick below
actions:
  pick:
    params: {x: brick, s: support}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [holding(x), clear(s)]
    del: [hand_empty, on(x, s), pressed(x)]
  place:
    params: {x: brick, s: support}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
  press:
    params: {x: brick, s: brick}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [pressed(x)]
    del: []
init: [hand_empty, on(red, table), on(green, table), on(blue, table),
       clear(red), clear(green), clear(blue), clear(table), clear(target)]
goal: [on(red, target), on(green, red), on(blue, green), pressed(green), pressed(blue)]
