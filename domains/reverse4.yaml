# A 4-brick tower that starts stacked on spot_a (red at the bottom, yellow on top) is rebuilt
# reversed on spot_b (yellow at the bottom, red on top). The start layout is the physics:
# section's `start: {on: ...}`; init must say the same (btforge check compares them).
domain: reverse4
types:
  brick: [red, green, blue, yellow]
  table_top: [table]          # the table holds any number of bricks (clear(table) always holds)
  spot: [spot_a, spot_b]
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
init: [hand_empty, on(red, spot_a), on(green, red), on(blue, green), on(yellow, blue),
       clear(yellow), clear(table), clear(spot_b)]
goal: [on(yellow, spot_b), on(blue, yellow), on(green, blue), on(red, green)]

# The Simbody scene (btforge/sim/scene_config.hpp, docs/file-formats.md "The physics: section").
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}     # a 2x2 Duplo brick, studs excluded
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0}   # carry_height derived
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:                       # home: where place_on_table(x, table) (and a knock) puts a stacked brick
    red:    {start: {on: spot_a}, home: [-0.06, -0.08, 0]}
    green:  {start: {on: red},    home: [-0.02, -0.08, 0]}
    blue:   {start: {on: green},  home: [0.02, -0.08, 0]}
    yellow: {start: {on: blue},   home: [0.06, -0.08, 0]}
  places:
    table:  {kind: table}
    spot_a: {kind: spot, at: [-0.06, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_b: {kind: spot, at: [0.06, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
