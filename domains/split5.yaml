# Five bricks start as one tower on spot_a and are split: white and red onto spot_b, blue and
# green onto spot_c, yellow stays on spot_a (the base must not move). A task PA-BT solves with
# 12 actions and the search with 10; the tree keeps PA-BT's as its fallback (btforge/planner/solve.cpp).
domain: split5
types:
  brick: [yellow, red, white, blue, green]
  table_top: [table]          # the table holds any number of bricks (clear(table) always holds)
  spot: [spot_a, spot_b, spot_c]
  place: [table_top, spot]
  stackable: [brick, spot]    # what place puts a brick on: it deletes clear(s)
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
  place_on_table:               # deletes nothing of the table, as in the physics world
    params: {x: brick, t: table_top}
    pre: [holding(x)]
    add: [on(x, t), hand_empty]
    del: [holding(x)]
init: [hand_empty, on(yellow, spot_a), on(red, yellow), on(white, red), on(blue, white), on(green, blue),
       clear(green), clear(table), clear(spot_b), clear(spot_c)]
goal: [on(white, spot_b), on(red, white), on(blue, spot_c), on(green, blue), on(yellow, spot_a)]
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0}
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    yellow: {start: {on: spot_a}, home: [-0.08, -0.09, 0], size: [0.0318, 0.0318, 0.0192], mass: 0.008}
    red:    {start: {on: yellow}, home: [-0.04, -0.09, 0]}
    white:  {start: {on: red},    home: [0.0, -0.09, 0]}
    blue:   {start: {on: white},  home: [0.04, -0.09, 0]}
    green:  {start: {on: blue},   home: [0.08, -0.09, 0]}
  places:
    table:  {kind: table}
    spot_a: {kind: spot, at: [-0.08, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_b: {kind: spot, at: [0.0, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_c: {kind: spot, at: [0.08, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
