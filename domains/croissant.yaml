# A croissant-like assembly: two horn bricks stand on their spots, the body brick bridges both
# horns, a tip brick sits on the body and is pressed down. The goal lists the parts top first
# (the order one describes the finished shape in), which is the wrong build order: the tip
# needs the body, the body needs both horns. At the start the tip lies on the left horn and
# the body on the table, so the left horn is blocked too.
domain: croissant
types:
  brick: [horn_left, horn_right, body, tip]
  place: [spot_left, spot_right, table1, table2, table3]
  support: [brick, place]
predicates:
  on: [brick, support]
  bridges: [brick, brick, brick]   # bridges(x, l, r): x rests on both l and r
  clear: [support]
  holding: [brick]
  hand_empty: []
  pressed: [brick]                 # studs merged with what is below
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
  pick_bridge:
    params: {x: brick, l: brick, r: brick}
    pre: [hand_empty, clear(x), bridges(x, l, r)]
    add: [holding(x), clear(l), clear(r)]
    del: [hand_empty, bridges(x, l, r), pressed(x)]
  place_bridge:
    params: {x: brick, l: brick, r: brick}
    pre: [holding(x), clear(l), clear(r), on(l, spot_left), on(r, spot_right)]
    add: [bridges(x, l, r), hand_empty]
    del: [holding(x), clear(l), clear(r)]
  press:
    params: {x: brick, s: brick}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [pressed(x)]
    del: []
init: [hand_empty, on(horn_left, table1), on(tip, horn_left), on(horn_right, table2), on(body, table3),
       clear(tip), clear(horn_right), clear(body), clear(spot_left), clear(spot_right)]
goal: [pressed(tip), on(tip, body), bridges(body, horn_left, horn_right),
       on(horn_left, spot_left), on(horn_right, spot_right)]
