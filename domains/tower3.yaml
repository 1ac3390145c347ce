# The thesis task: three Duplo-like bricks stacked red, green, blue on the target spot, each upper
# brick pressed so its studs merge with the brick below.
domain: tower3
types:
  brick: [red, green, blue]
  table_top: [table]          # the table holds any number of bricks (clear(table) always holds)
  spot: [target]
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
init: [hand_empty, on(red, table), on(green, table), on(blue, table),
       clear(red), clear(green), clear(blue), clear(table), clear(target)]
goal: [on(red, target), on(green, red), on(blue, green), pressed(green), pressed(blue)]

# The Simbody scene for `--world physics` (btforge/sim/scene_config.hpp). SI units: m, kg, N/m,
# s; angles in degrees. Poses are [x, y, yaw_deg] on the table top.
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}     # a 2x2 Duplo brick, studs excluded
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, carry_height: 0.10, release_height: 0.0, press_force: 3.0}
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:                                  # on a 10 cm circle round the target: no carry
    red:   {start: [0.05, -0.0866, 0]}       # passes over another brick
    green: {start: [0.10, 0.0, 0]}
    blue:  {start: [0.05, 0.0866, 0]}
  places:
    table:  {kind: table}                  # place_on_table(x, table) puts x back at its start pose
    # The tower's footprint: a tower knocked a little still stands on it (bricks on bricks: 1 mm).
    target: {kind: spot, at: [0.0, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
