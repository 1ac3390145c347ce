# Bricks of four sizes, stacked at the start (tests/viewer/browser_test.cpp): a 2x4 turned 90 deg,
# a double-height 2x2 on it, a 1x2 on that; a 1x1 and two 2x2 on the table. The names test the
# colour rule: red2 is red, base_blue blue; shredder, predator and greenhouse name no colour.
domain: mixed_sizes
types:
  brick: [base_blue, tall, shredder, predator, red2, greenhouse]
  table_top: [table]
  spot: [pad]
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
init: [hand_empty, on(base_blue, table), on(tall, base_blue), on(shredder, tall), on(predator, table),
       on(red2, table), on(greenhouse, table), clear(shredder), clear(predator), clear(red2), clear(greenhouse),
       clear(table), clear(pad)]
goal: [on(red2, pad)]
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0, press_force: 3.0}
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    base_blue: {start: [0.08, 0.0, 90], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    tall: {start: {on: base_blue}, home: [0.08, 0.08, 0], size: [0.0318, 0.0318, 0.0384], mass: 0.011}
    shredder: {start: {on: tall}, home: [0.08, -0.08, 0], size: [0.0159, 0.0318, 0.0192], mass: 0.003}
    predator: {start: [-0.08, 0.0, 0], size: [0.0159, 0.0159, 0.0192], mass: 0.0015}
    red2: {start: [0.0, 0.08, 0]}
    greenhouse: {start: [-0.08, 0.08, 0]}
  places:
    table: {kind: table}
    pad: {kind: spot, at: [0.0, -0.08, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
