# Two 3-brick towers, red-green-blue on spot_a and yellow-white-black on spot_b, each upper
# brick pressed; each tower's bricks start on a 7 cm arc on the outer side of its spot.
domain: towers2x3
types:
  brick: [red, green, blue, yellow, white, black]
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
  pressed: [brick]           # studs merged with the brick below
actions:
  pick:
    params: {x: brick, s: support}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [holding(x), clear(s)]
    del: [hand_empty, on(x, s), pressed(x)]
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
  press:
    params: {x: brick, s: brick}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [pressed(x)]
    del: []
init: [hand_empty, on(red, table), on(green, table), on(blue, table), on(yellow, table),
       on(white, table), on(black, table), clear(red), clear(green), clear(blue), clear(yellow),
       clear(white), clear(black), clear(table), clear(spot_a), clear(spot_b)]
goal: [on(red, spot_a), on(green, red), on(blue, green), on(yellow, spot_b), on(white, yellow),
       on(black, white), pressed(green), pressed(blue), pressed(white), pressed(black)]

# The Simbody scene (btforge/sim/scene_config.hpp, docs/file-formats.md "The physics: section").
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}     # a 2x2 Duplo brick, studs excluded
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0, press_force: 3.0}   # carry_height derived
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    red: {start: [-0.1150, -0.0606, 0]}
    green: {start: [-0.1500, 0.0000, 0]}
    blue: {start: [-0.1150, 0.0606, 0]}
    yellow: {start: [0.1150, -0.0606, 0]}
    white: {start: [0.1500, 0.0000, 0]}
    black: {start: [0.1150, 0.0606, 0]}
  places:
    table: {kind: table}
    spot_a: {kind: spot, at: [-0.080, 0.000, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_b: {kind: spot, at: [0.080, 0.000, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
