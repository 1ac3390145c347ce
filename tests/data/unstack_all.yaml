# Two stacks of mixed sizes; every brick must end on the table, which therefore holds four bricks
# at once (tests/physics/scene_episode_test.cpp: the symbolic and the physics world agree on it).
domain: unstack_all
types:
  brick: [big, small1, long, small2]
  table_top: [table]
  spot: [spot_a, spot_b]
  place: [table_top, spot]
  stackable: [brick, spot]
  support: [brick, place]
predicates:
  on: [brick, support]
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
    params: {x: brick, s: stackable}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
  place_on_table:
    params: {x: brick, t: table_top}
    pre: [holding(x)]
    add: [on(x, t), hand_empty]
    del: [holding(x)]
init: [hand_empty, on(big, spot_a), on(small1, big), on(long, spot_b), on(small2, long),
       clear(small1), clear(small2), clear(table)]
goal: [on(big, table), on(small1, table), on(long, table), on(small2, table)]
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}
  bricks:
    big:    {start: {on: spot_a}, home: [-0.08, -0.09, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    small1: {start: {on: big},    home: [-0.02, -0.09, 0]}
    long:   {start: {on: spot_b}, home: [0.04, -0.09, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    small2: {start: {on: long},   home: [0.10, -0.09, 0]}
  places:
    table:  {kind: table}
    spot_a: {kind: spot, at: [-0.07, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_b: {kind: spot, at: [0.07, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
