# A conformance scene of bench_conformance (bench/RESULTS.md "Symbolic timings from the scene"):
# six small 1x1 bricks (half a Duplo brick each way) 7-16 cm from the target, stacked six high
# and pressed; a slower gripper with a longer, slower approach and a longer press. Not a shipped
# domain.
domain: small6
types:
  brick: [red, green, blue, yellow, white, black]
  table_top: [table]
  spot: [target]
  place: [table_top, spot]
  stackable: [brick, spot]
  support: [brick, place]
predicates:
  on: [brick, support]
  clear: [support]
  holding: [brick]
  hand_empty: []
  pressed: [brick]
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
  place_on_table:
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
       clear(white), clear(black), clear(table), clear(target)]
goal: [on(red, target), on(green, red), on(blue, green), on(yellow, blue), on(white, yellow),
       on(black, white), pressed(green), pressed(blue), pressed(yellow), pressed(white), pressed(black)]

physics:
  brick: {size: [0.016, 0.016, 0.0096], mass: 0.0015}
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.2, release_height: 0.0, press_force: 3.0, press_hold: 0.15,
            approach_distance: 0.04, approach_speed: 0.06, approach_stop: 0.15}   # carry_height derived
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    red: {start: [0.07, 0.0, 0]}
    green: {start: [0.0, 0.09, 20]}
    blue: {start: [-0.11, 0.0, 0]}
    yellow: {start: [0.0, -0.13, 45]}
    white: {start: [0.14, 0.06, 0]}
    black: {start: [-0.10, -0.12, 0]}
  places:
    table: {kind: table}
    target: {kind: spot, at: [0.0, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
