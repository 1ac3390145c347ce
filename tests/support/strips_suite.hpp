#pragma once
// The planning benchmark's instances (bench/planner/bench_planner_suite.cpp, also loaded by
// tests/planner/search_test.cpp): seeded generators
// of STRIPS versions of IPC domains, written as btforge YAML. The domains follow the IPC
// formulations (action names, predicates, what a goal asks for) with these changes, because YAML
// parameters bind distinct objects and there are no numeric fluents: zenotravel's fuel and
// tpp's quantities are objects (fuel levels with next(l, l'); one object per unit of goods);
// freecell's free-cell and free-column counters are cell objects and a base object per column;
// storage's transit area is one load area per depot. Deterministic for (size, seed): they use
// std::mt19937_64's raw output only.
#include <cstdint>
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "tests/support/blocksworld_gen.hpp"

namespace btforge::bench {

struct Instance {
  std::string domain;  // "gripper"
  std::string name;    // "gripper-8-0"
  int size = 0;
  std::string yaml;
};

namespace detail {

inline std::string names(const std::string& prefix, int n, int from = 1) {
  std::string t;
  for (int i = 0; i < n; ++i) t += (i ? ", " : "") + prefix + std::to_string(i + from);
  return t;
}
inline std::string nm(const std::string& prefix, int i) { return prefix + std::to_string(i + 1); }
struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed * 0x9e3779b97f4a7c15ULL + 12345) {}
  int operator()(int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); }
  // The same draw as a position in a table of n > 0 entries.
  std::size_t index_below(std::size_t n) { return g() % n; }
};
// Joins atoms into a YAML flow list.
struct Atoms {
  std::vector<std::string> v;
  void add(const std::string& a) { v.push_back(a); }
  std::string str() const {
    std::string t = "[";
    for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + v[i];
    return t + "]";
  }
};
inline std::string task(const std::string& header, const Atoms& init, const Atoms& goal) {
  return header + "init: " + init.str() + "\ngoal: " + goal.str() + "\n";
}

}  // namespace detail

// Gripper: n balls from room a to room b with two grippers.
inline std::string gripper_yaml(int balls) {
  using namespace detail;
  std::string y = "domain: gripper\ntypes:\n  room: [rooma, roomb]\n  ball: [" + names("ball", balls) +
                  "]\n  gripper: [left, right]\n";
  y += R"(predicates:
  at_robby: [room]
  at: [ball, room]
  free: [gripper]
  carry: [ball, gripper]
actions:
  move:
    params: {from: room, to: room}
    pre: [at_robby(from)]
    add: [at_robby(to)]
    del: [at_robby(from)]
  pick:
    params: {obj: ball, room: room, g: gripper}
    pre: [at(obj, room), at_robby(room), free(g)]
    add: [carry(obj, g)]
    del: [at(obj, room), free(g)]
  drop:
    params: {obj: ball, room: room, g: gripper}
    pre: [carry(obj, g), at_robby(room)]
    add: [at(obj, room), free(g)]
    del: [carry(obj, g)]
)";
  Atoms init, goal;
  init.add("at_robby(rooma)");
  init.add("free(left)");
  init.add("free(right)");
  for (int i = 0; i < balls; ++i) {
    init.add("at(" + nm("ball", i) + ", rooma)");
    goal.add("at(" + nm("ball", i) + ", roomb)");
  }
  return task(y, init, goal);
}

// Miconic (STRIPS): an elevator serves n passengers over `floors` floors.
inline std::string miconic_yaml(int passengers, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int floors = std::max(3, passengers);
  std::string y = "domain: miconic\ntypes:\n  floor: [" + names("fl", floors) + "]\n  passenger: [" +
                  names("pass", passengers) + "]\n";
  y += R"(predicates:
  origin: [passenger, floor]
  destin: [passenger, floor]
  above: [floor, floor]
  boarded: [passenger]
  served: [passenger]
  lift_at: [floor]
actions:
  board:
    params: {f: floor, q: passenger}
    pre: [lift_at(f), origin(q, f)]
    add: [boarded(q)]
  depart:
    params: {f: floor, q: passenger}
    pre: [lift_at(f), destin(q, f), boarded(q)]
    add: [served(q)]
    del: [boarded(q)]
  up:
    params: {f1: floor, f2: floor}
    pre: [lift_at(f1), above(f1, f2)]
    add: [lift_at(f2)]
    del: [lift_at(f1)]
  down:
    params: {f1: floor, f2: floor}
    pre: [lift_at(f1), above(f2, f1)]
    add: [lift_at(f2)]
    del: [lift_at(f1)]
)";
  Atoms init, goal;
  for (int i = 0; i < floors; ++i)
    for (int j = i + 1; j < floors; ++j) init.add("above(" + nm("fl", i) + ", " + nm("fl", j) + ")");
  init.add("lift_at(fl1)");
  for (int p = 0; p < passengers; ++p) {
    const int o = rng(floors);
    int d = rng(floors - 1);
    if (d >= o) ++d;
    init.add("origin(" + nm("pass", p) + ", " + nm("fl", o) + ")");
    init.add("destin(" + nm("pass", p) + ", " + nm("fl", d) + ")");
    goal.add("served(" + nm("pass", p) + ")");
  }
  return task(y, init, goal);
}

// Logistics: `cities` cities of 2 locations (one an airport), a truck per city, 2 airplanes.
inline std::string logistics_yaml(int packages, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int cities = 2 + packages / 3;
  std::string locs, airports;
  for (int c = 0; c < cities; ++c) {
    locs += std::string(c ? ", " : "") + "apt" + std::to_string(c + 1) + ", pos" + std::to_string(c + 1);
    airports += std::string(c ? ", " : "") + "apt" + std::to_string(c + 1);
  }
  std::string y =
      "domain: logistics\ntypes:\n  package: [" + names("pkg", packages) + "]\n  truck: [" + names("trk", cities) +
      "]\n  airplane: [plane1, plane2]\n  vehicle: [truck, airplane]\n  location: [" + locs + "]\n  airport: [" +
      airports + "]\n  city: [" + names("city", cities) + "]\n  thing: [package, vehicle]\n";
  y += R"(predicates:
  in_city: [location, city]
  at: [thing, location]
  in: [package, vehicle]
actions:
  load_truck:
    params: {obj: package, t: truck, loc: location}
    pre: [at(t, loc), at(obj, loc)]
    add: [in(obj, t)]
    del: [at(obj, loc)]
  load_airplane:
    params: {obj: package, a: airplane, loc: airport}
    pre: [at(obj, loc), at(a, loc)]
    add: [in(obj, a)]
    del: [at(obj, loc)]
  unload_truck:
    params: {obj: package, t: truck, loc: location}
    pre: [at(t, loc), in(obj, t)]
    add: [at(obj, loc)]
    del: [in(obj, t)]
  unload_airplane:
    params: {obj: package, a: airplane, loc: airport}
    pre: [in(obj, a), at(a, loc)]
    add: [at(obj, loc)]
    del: [in(obj, a)]
  drive_truck:
    params: {t: truck, from: location, to: location, c: city}
    pre: [at(t, from), in_city(from, c), in_city(to, c)]
    add: [at(t, to)]
    del: [at(t, from)]
  fly_airplane:
    params: {a: airplane, from: airport, to: airport}
    pre: [at(a, from)]
    add: [at(a, to)]
    del: [at(a, from)]
)";
  Atoms init, goal;
  const auto loc = [](int c, int k) { return (k ? "pos" : "apt") + std::to_string(c + 1); };
  for (int c = 0; c < cities; ++c) {
    init.add("in_city(" + loc(c, 0) + ", " + nm("city", c) + ")");
    init.add("in_city(" + loc(c, 1) + ", " + nm("city", c) + ")");
    init.add("at(" + nm("trk", c) + ", " + loc(c, rng(2)) + ")");
  }
  init.add("at(plane1, " + loc(rng(cities), 0) + ")");
  init.add("at(plane2, " + loc(rng(cities), 0) + ")");
  for (int p = 0; p < packages; ++p) {
    const int from = rng(cities * 2);
    int to = rng(cities * 2 - 1);
    if (to >= from) ++to;
    init.add("at(" + nm("pkg", p) + ", " + loc(from / 2, from % 2) + ")");
    goal.add("at(" + nm("pkg", p) + ", " + loc(to / 2, to % 2) + ")");
  }
  return task(y, init, goal);
}

// Driverlog: drivers walk paths and drive trucks along links to carry packages; goals place
// packages, drivers and trucks.
inline std::string driverlog_yaml(int packages, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int locs = 3 + packages / 2, drivers = 2, trucks = 2;
  // Road links: a ring plus chords; paths: a footpath point between ring neighbours.
  std::string y = "domain: driverlog\ntypes:\n  location: [" + names("loc", locs) + ", " + names("walk", locs) +
                  "]\n  driver: [" + names("drv", drivers) + "]\n  truck: [" + names("trk", trucks) + "]\n  pkg: [" +
                  names("pkg", packages) + "]\n  obj: [driver, truck, pkg]\n";
  y += R"(predicates:
  at: [obj, location]
  in: [pkg, truck]
  driving: [driver, truck]
  link: [location, location]
  path: [location, location]
  empty: [truck]
actions:
  load_truck:
    params: {o: pkg, t: truck, l: location}
    pre: [at(t, l), at(o, l)]
    add: [in(o, t)]
    del: [at(o, l)]
  unload_truck:
    params: {o: pkg, t: truck, l: location}
    pre: [at(t, l), in(o, t)]
    add: [at(o, l)]
    del: [in(o, t)]
  board_truck:
    params: {d: driver, t: truck, l: location}
    pre: [at(t, l), at(d, l), empty(t)]
    add: [driving(d, t)]
    del: [at(d, l), empty(t)]
  disembark_truck:
    params: {d: driver, t: truck, l: location}
    pre: [at(t, l), driving(d, t)]
    add: [at(d, l), empty(t)]
    del: [driving(d, t)]
  drive_truck:
    params: {t: truck, from: location, to: location, d: driver}
    pre: [at(t, from), driving(d, t), link(from, to)]
    add: [at(t, to)]
    del: [at(t, from)]
  walk:
    params: {d: driver, from: location, to: location}
    pre: [at(d, from), path(from, to)]
    add: [at(d, to)]
    del: [at(d, from)]
)";
  Atoms init, goal;
  const auto both = [&](const std::string& p, const std::string& a, const std::string& b) {
    init.add(p + "(" + a + ", " + b + ")");
    init.add(p + "(" + b + ", " + a + ")");
  };
  for (int i = 0; i < locs; ++i) {
    both("link", nm("loc", i), nm("loc", (i + 1) % locs));
    both("path", nm("loc", i), nm("walk", i));
    both("path", nm("walk", i), nm("loc", (i + 1) % locs));
  }
  for (int i = 0; i + 2 < locs; i += 3) both("link", nm("loc", i), nm("loc", i + 2));
  for (int d = 0; d < drivers; ++d) {
    init.add("at(" + nm("drv", d) + ", " + nm("loc", rng(locs)) + ")");
    goal.add("at(" + nm("drv", d) + ", " + nm("loc", rng(locs)) + ")");
  }
  for (int t = 0; t < trucks; ++t) {
    init.add("at(" + nm("trk", t) + ", " + nm("loc", rng(locs)) + ")");
    init.add("empty(" + nm("trk", t) + ")");
    if (t == 0) goal.add("at(" + nm("trk", t) + ", " + nm("loc", rng(locs)) + ")");
  }
  for (int p = 0; p < packages; ++p) {
    init.add("at(" + nm("pkg", p) + ", " + nm("loc", rng(locs)) + ")");
    goal.add("at(" + nm("pkg", p) + ", " + nm("loc", rng(locs)) + ")");
  }
  return task(y, init, goal);
}

// Satellite: satellites with instruments that support modes turn to directions, calibrate on
// their calibration target and take images.
inline std::string satellite_yaml(int images, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int sats = 1 + images / 4, instruments = sats * 2, modes = 3, dirs = 3 + images;
  std::string y = "domain: satellite\ntypes:\n  satellite: [" + names("sat", sats) + "]\n  instrument: [" +
                  names("ins", instruments) + "]\n  mode: [" + names("mode", modes) + "]\n  direction: [" +
                  names("dir", dirs) + "]\n";
  y += R"(predicates:
  on_board: [instrument, satellite]
  supports: [instrument, mode]
  pointing: [satellite, direction]
  power_avail: [satellite]
  power_on: [instrument]
  calibrated: [instrument]
  have_image: [direction, mode]
  calibration_target: [instrument, direction]
actions:
  turn_to:
    params: {s: satellite, d_new: direction, d_prev: direction}
    pre: [pointing(s, d_prev)]
    add: [pointing(s, d_new)]
    del: [pointing(s, d_prev)]
  switch_on:
    params: {i: instrument, s: satellite}
    pre: [on_board(i, s), power_avail(s)]
    add: [power_on(i)]
    del: [calibrated(i), power_avail(s)]
  switch_off:
    params: {i: instrument, s: satellite}
    pre: [on_board(i, s), power_on(i)]
    add: [power_avail(s)]
    del: [power_on(i)]
  calibrate:
    params: {s: satellite, i: instrument, d: direction}
    pre: [on_board(i, s), calibration_target(i, d), pointing(s, d), power_on(i)]
    add: [calibrated(i)]
  take_image:
    params: {s: satellite, d: direction, i: instrument, m: mode}
    pre: [calibrated(i), on_board(i, s), supports(i, m), power_on(i), pointing(s, d)]
    add: [have_image(d, m)]
)";
  Atoms init, goal;
  for (int s = 0; s < sats; ++s) {
    init.add("power_avail(" + nm("sat", s) + ")");
    init.add("pointing(" + nm("sat", s) + ", " + nm("dir", rng(dirs)) + ")");
  }
  for (int i = 0; i < instruments; ++i) {
    init.add("on_board(" + nm("ins", i) + ", " + nm("sat", i / 2) + ")");
    const int m = rng(modes);
    init.add("supports(" + nm("ins", i) + ", " + nm("mode", m) + ")");
    init.add("supports(" + nm("ins", i) + ", " + nm("mode", (m + 1) % modes) + ")");
    init.add("calibration_target(" + nm("ins", i) + ", " + nm("dir", rng(dirs)) + ")");
  }
  for (int k = 0; k < images; ++k)
    goal.add("have_image(" + nm("dir", 1 + k % (dirs - 1)) + ", " + nm("mode", rng(modes)) + ")");
  if (images > 2) goal.add("pointing(sat1, " + nm("dir", rng(dirs)) + ")");
  return task(y, init, goal);
}

// Visitall: visit every cell of an n x n grid, starting at a cell the seed picks.
inline std::string visitall_yaml(int n, std::uint64_t seed = 0) {
  using namespace detail;
  std::string cells;
  const auto cell = [](int r, int c) { return "c" + std::to_string(r) + "_" + std::to_string(c); };
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) cells += std::string(r || c ? ", " : "") + cell(r, c);
  std::string y = "domain: visitall\ntypes:\n  place: [" + cells + "]\n";
  y += R"(predicates:
  connected: [place, place]
  at_robot: [place]
  visited: [place]
actions:
  move:
    params: {from: place, to: place}
    pre: [at_robot(from), connected(from, to)]
    add: [at_robot(to), visited(to)]
    del: [at_robot(from)]
)";
  Atoms init, goal;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      if (r + 1 < n) {
        init.add("connected(" + cell(r, c) + ", " + cell(r + 1, c) + ")");
        init.add("connected(" + cell(r + 1, c) + ", " + cell(r, c) + ")");
      }
      if (c + 1 < n) {
        init.add("connected(" + cell(r, c) + ", " + cell(r, c + 1) + ")");
        init.add("connected(" + cell(r, c + 1) + ", " + cell(r, c) + ")");
      }
      goal.add("visited(" + cell(r, c) + ")");
    }
  const int start = static_cast<int>(seed % static_cast<std::uint64_t>(n * n));
  init.add("at_robot(" + cell(start / n, start % n) + ")");
  init.add("visited(" + cell(start / n, start % n) + ")");
  return task(y, init, goal);
}

// Zenotravel (STRIPS): aircraft fly people between cities burning one fuel level (two when
// zooming), refuel one level at a time.
inline std::string zenotravel_yaml(int people, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int cities = 3 + people / 3, planes = 1 + people / 4, levels = 4;
  std::string y = "domain: zenotravel\ntypes:\n  aircraft: [" + names("craft", planes) + "]\n  person: [" +
                  names("pers", people) + "]\n  city: [" + names("town", cities) + "]\n  flevel: [" +
                  names("lev", levels, 0) + "]\n  locatable: [aircraft, person]\n";
  y += R"(predicates:
  at: [locatable, city]
  in: [person, aircraft]
  fuel_level: [aircraft, flevel]
  next: [flevel, flevel]
actions:
  board:
    params: {q: person, a: aircraft, c: city}
    pre: [at(q, c), at(a, c)]
    add: [in(q, a)]
    del: [at(q, c)]
  debark:
    params: {q: person, a: aircraft, c: city}
    pre: [in(q, a), at(a, c)]
    add: [at(q, c)]
    del: [in(q, a)]
  fly:
    params: {a: aircraft, c1: city, c2: city, l1: flevel, l2: flevel}
    pre: [at(a, c1), fuel_level(a, l1), next(l2, l1)]
    add: [at(a, c2), fuel_level(a, l2)]
    del: [at(a, c1), fuel_level(a, l1)]
  zoom:
    params: {a: aircraft, c1: city, c2: city, l1: flevel, l2: flevel, l3: flevel}
    pre: [at(a, c1), fuel_level(a, l1), next(l2, l1), next(l3, l2)]
    add: [at(a, c2), fuel_level(a, l3)]
    del: [at(a, c1), fuel_level(a, l1)]
  refuel:
    params: {a: aircraft, c: city, l: flevel, l1: flevel}
    pre: [fuel_level(a, l), next(l, l1), at(a, c)]
    add: [fuel_level(a, l1)]
    del: [fuel_level(a, l)]
)";
  Atoms init, goal;
  for (int l = 0; l + 1 < levels; ++l) init.add("next(" + nm("lev", l - 1) + ", " + nm("lev", l) + ")");
  for (int a = 0; a < planes; ++a) {
    init.add("at(" + nm("craft", a) + ", " + nm("town", rng(cities)) + ")");
    init.add("fuel_level(" + nm("craft", a) + ", " + nm("lev", rng(levels) - 1) + ")");
    if (a == 0) goal.add("at(" + nm("craft", a) + ", " + nm("town", rng(cities)) + ")");
  }
  for (int q = 0; q < people; ++q) {
    const int from = rng(cities);
    int to = rng(cities - 1);
    if (to >= from) ++to;
    init.add("at(" + nm("pers", q) + ", " + nm("town", from) + ")");
    goal.add("at(" + nm("pers", q) + ", " + nm("town", to) + ")");
  }
  return task(y, init, goal);
}

// Depot: hoists at depots and distributors stack crates on pallets and load them into trucks.
inline std::string depot_yaml(int crates, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int depots = 1 + crates / 6, distributors = 1 + crates / 6, places = depots + distributors;
  const int pallets = places + crates / 4, trucks = 2;
  std::string pl;
  for (int i = 0; i < depots; ++i) pl += std::string(i ? ", " : "") + nm("depot", i);
  for (int i = 0; i < distributors; ++i) pl += ", " + nm("distr", i);
  std::string y = "domain: depot\ntypes:\n  place: [" + pl + "]\n  truck: [" + names("trk", trucks) + "]\n  hoist: [" +
                  names("hoist", places) + "]\n  pallet: [" + names("pallet", pallets) + "]\n  crate: [" +
                  names("crate", crates) + "]\n  surface: [pallet, crate]\n  locatable: [truck, hoist, surface]\n";
  y += R"(predicates:
  at: [locatable, place]
  on: [crate, surface]
  in: [crate, truck]
  lifting: [hoist, crate]
  available: [hoist]
  clear: [surface]
actions:
  drive:
    params: {x: truck, y: place, z: place}
    pre: [at(x, y)]
    add: [at(x, z)]
    del: [at(x, y)]
  lift:
    params: {x: hoist, y: crate, z: surface, p: place}
    pre: [at(x, p), available(x), at(y, p), on(y, z), clear(y)]
    add: [lifting(x, y), clear(z)]
    del: [at(y, p), clear(y), available(x), on(y, z)]
  drop:
    params: {x: hoist, y: crate, z: surface, p: place}
    pre: [at(x, p), at(z, p), clear(z), lifting(x, y)]
    add: [available(x), at(y, p), clear(y), on(y, z)]
    del: [lifting(x, y), clear(z)]
  load:
    params: {x: hoist, y: crate, z: truck, p: place}
    pre: [at(x, p), at(z, p), lifting(x, y)]
    add: [in(y, z), available(x)]
    del: [lifting(x, y)]
  unload:
    params: {x: hoist, y: crate, z: truck, p: place}
    pre: [at(x, p), at(z, p), available(x), in(y, z)]
    add: [lifting(x, y)]
    del: [in(y, z), available(x)]
)";
  const auto place = [&](int i) { return i < depots ? nm("depot", i) : nm("distr", i - depots); };
  Atoms init, goal;
  for (int h = 0; h < places; ++h) {
    init.add("at(" + nm("hoist", h) + ", " + place(h) + ")");
    init.add("available(" + nm("hoist", h) + ")");
  }
  for (int t = 0; t < trucks; ++t) init.add("at(" + nm("trk", t) + ", " + place(rng(places)) + ")");
  // Stacks: each pallet's top surface; crates go on a random pallet's stack.
  bt::IdVector<std::string, int> top(static_cast<std::size_t>(pallets));  // by pallet
  bt::IdVector<int, int> where(static_cast<std::size_t>(pallets));
  for (int p = 0; p < pallets; ++p) {
    top[p] = nm("pallet", p);
    where[p] = p < places ? p : rng(places);
    init.add("at(" + nm("pallet", p) + ", " + place(where[p]) + ")");
  }
  for (int c = 0; c < crates; ++c) {
    const int p = rng(pallets);
    init.add("on(" + nm("crate", c) + ", " + top[p] + ")");
    init.add("at(" + nm("crate", c) + ", " + place(where[p]) + ")");
    top[p] = nm("crate", c);
  }
  for (const auto& t : top) init.add("clear(" + t + ")");
  // Goal: a random re-stacking of about two thirds of the crates.
  bt::IdVector<std::string, int> gtop(static_cast<std::size_t>(pallets));
  for (int p = 0; p < pallets; ++p) gtop[p] = nm("pallet", p);
  for (int c = 0; c < crates; ++c) {
    const int p = rng(pallets);
    if (rng(3) != 0) goal.add("on(" + nm("crate", c) + ", " + gtop[p] + ")");
    gtop[p] = nm("crate", c);
  }
  if (goal.v.empty()) goal.add("on(" + nm("crate", crates - 1) + ", pallet1)");
  return task(y, init, goal);
}

// Storage: hoists move crates from a container into the store areas of a depot. The hoists move
// between adjacent store areas that are clear and go in and out through the load area, which
// borders the depot's whole first row (with a single entrance cell, a crate dropped there
// blocks the way and the greedy search gets lost from 7 crates on: see bench/RESULTS.md).
inline std::string storage_yaml(int crates, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int side = 2 + crates / 4;  // depot: side x side store areas
  const int hoists = 1 + crates / 5;
  std::string areas;
  const auto cell = [](int r, int c) { return "dep_" + std::to_string(r) + "_" + std::to_string(c); };
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) areas += std::string(r || c ? ", " : "") + cell(r, c);
  for (int k = 0; k < crates; ++k) areas += ", " + nm("cont", k);
  std::string y = "domain: storage\ntypes:\n  hoist: [" + names("hoist", hoists) + "]\n  crate: [" +
                  names("crate", crates) + "]\n  storearea: [" + areas +
                  "]\n  transitarea: [loadarea]\n  area: [storearea, transitarea]\n  place: [depot1, container1]\n";
  y += R"(predicates:
  clear: [storearea]
  in: [storearea, place]
  in_place: [crate, place]
  on: [crate, storearea]
  connected: [area, area]
  at: [hoist, area]
  available: [hoist]
  lifting: [hoist, crate]
actions:
  lift:
    params: {h: hoist, c: crate, a1: storearea, a2: area, p: place}
    pre: [connected(a1, a2), at(h, a2), available(h), on(c, a1), in(a1, p)]
    add: [lifting(h, c), clear(a1)]
    del: [on(c, a1), in_place(c, p), available(h)]
  drop:
    params: {h: hoist, c: crate, a1: storearea, a2: area, p: place}
    pre: [connected(a1, a2), at(h, a2), lifting(h, c), clear(a1), in(a1, p)]
    add: [on(c, a1), in_place(c, p), available(h)]
    del: [lifting(h, c), clear(a1)]
  move:
    params: {h: hoist, from: storearea, to: storearea}
    pre: [at(h, from), clear(to), connected(from, to)]
    add: [at(h, to), clear(from)]
    del: [at(h, from), clear(to)]
  go_out:
    params: {h: hoist, from: storearea, to: transitarea}
    pre: [at(h, from), connected(from, to)]
    add: [at(h, to), clear(from)]
    del: [at(h, from)]
  go_in:
    params: {h: hoist, from: transitarea, to: storearea}
    pre: [at(h, from), connected(from, to), clear(to)]
    add: [at(h, to)]
    del: [at(h, from), clear(to)]
)";
  Atoms init, goal;
  const auto both = [&](const std::string& a, const std::string& b) {
    init.add("connected(" + a + ", " + b + ")");
    init.add("connected(" + b + ", " + a + ")");
  };
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      init.add("in(" + cell(r, c) + ", depot1)");
      init.add("clear(" + cell(r, c) + ")");
      if (r + 1 < side) both(cell(r, c), cell(r + 1, c));
      if (c + 1 < side) both(cell(r, c), cell(r, c + 1));
    }
  for (int c = 0; c < side; ++c) both(cell(0, c), "loadarea");  // the depot's first row opens onto the load area
  for (int k = 0; k < crates; ++k) {
    init.add("in(" + nm("cont", k) + ", container1)");
    both(nm("cont", k), "loadarea");
    init.add("on(" + nm("crate", k) + ", " + nm("cont", k) + ")");
    init.add("in_place(" + nm("crate", k) + ", container1)");
    goal.add("in_place(" + nm("crate", k) + ", depot1)");
  }
  for (int h = 0; h < hoists; ++h) {
    init.add("available(" + nm("hoist", h) + ")");
    if (h == 0) {
      init.add("at(hoist1, loadarea)");
    } else {
      // The other hoists start inside the depot, each on its own cell (counted from the far end).
      const int k = side * side - h;
      const std::string a = cell(k / side, k % side);
      init.add("at(" + nm("hoist", h) + ", " + a + ")");
      init.v.erase(std::find(init.v.begin(), init.v.end(), "clear(" + a + ")"));
    }
  }
  return task(y, init, goal);
}

// TPP (STRIPS, one object per unit of goods): trucks drive between the depot and markets,
// buy units on sale there, load them and unload them at the depot (stored).
inline std::string tpp_yaml(int units, std::uint64_t seed) {
  using namespace detail;
  Rng rng(seed);
  const int markets = 2 + units / 4, trucks = 1 + units / 8;
  std::string y = "domain: tpp\ntypes:\n  unit: [" + names("unit", units) + "]\n  market: [" +
                  names("market", markets) + "]\n  depot: [depot1]\n  place: [market, depot]\n  truck: [" +
                  names("trk", trucks) + "]\n";
  y += R"(predicates:
  connected: [place, place]
  at: [truck, place]
  on_sale: [unit, market]
  ready_to_load: [unit, market]
  loaded: [unit, truck]
  stored: [unit]
actions:
  drive:
    params: {t: truck, from: place, to: place}
    pre: [at(t, from), connected(from, to)]
    add: [at(t, to)]
    del: [at(t, from)]
  buy:
    params: {t: truck, u: unit, m: market}
    pre: [at(t, m), on_sale(u, m)]
    add: [ready_to_load(u, m)]
    del: [on_sale(u, m)]
  load:
    params: {u: unit, t: truck, m: market}
    pre: [at(t, m), ready_to_load(u, m)]
    add: [loaded(u, t)]
    del: [ready_to_load(u, m)]
  unload:
    params: {t: truck, u: unit, d: depot}
    pre: [at(t, d), loaded(u, t)]
    add: [stored(u)]
    del: [loaded(u, t)]
)";
  Atoms init, goal;
  const auto both = [&](const std::string& a, const std::string& b) {
    init.add("connected(" + a + ", " + b + ")");
    init.add("connected(" + b + ", " + a + ")");
  };
  for (int m = 0; m < markets; ++m) {
    both("depot1", nm("market", m));
    if (m + 1 < markets) both(nm("market", m), nm("market", m + 1));
  }
  for (int t = 0; t < trucks; ++t) init.add("at(" + nm("trk", t) + ", depot1)");
  for (int u = 0; u < units; ++u) {
    init.add("on_sale(" + nm("unit", u) + ", " + nm("market", rng(markets)) + ")");
    if (rng(4) != 0 || u == 0) goal.add("stored(" + nm("unit", u) + ")");
  }
  return task(y, init, goal);
}

// Freecell with `suits` suits of `values` cards each, 4 free cells and `columns` columns. Cards
// stack on a card one value higher of the other colour, or on an empty column's base; they go
// home in order of value per suit.
inline std::string freecell_yaml(int values, std::uint64_t seed, int suits = 4, int columns = 4) {
  using namespace detail;
  Rng rng(seed);
  const char* suit_names[] = {"hearts", "spades", "diamonds", "clubs"};  // red, black, red, black
  const auto card = [&](int s, int v) { return std::string(suit_names[s]).substr(0, 1) + std::to_string(v + 1); };
  std::string cards, homes;
  for (int s = 0; s < suits; ++s) {
    homes += std::string(s ? ", " : "") + "home_" + suit_names[s];
    for (int v = 0; v < values; ++v) cards += std::string(s || v ? ", " : "") + card(s, v);
  }
  std::string y = "domain: freecell\ntypes:\n  card: [" + cards + "]\n  base: [" + names("colbase", columns) +
                  "]\n  support: [card, base]\n  cell: [" + names("cell", 4) + "]\n  homebase: [" + homes +
                  "]\n  pile: [card, homebase]\n";
  y += R"(predicates:
  on: [card, support]
  clear: [support]
  incell: [card, cell]
  cellfree: [cell]
  home: [pile]
  canstack: [card, card]
  homesucc: [pile, card]
actions:
  move:
    params: {c: card, from: support, to: card}
    pre: [clear(c), on(c, from), clear(to), canstack(c, to)]
    add: [on(c, to), clear(from)]
    del: [on(c, from), clear(to)]
  move_to_empty:
    params: {c: card, from: card, to: base}
    pre: [clear(c), on(c, from), clear(to)]
    add: [on(c, to), clear(from)]
    del: [on(c, from), clear(to)]
  sendtofree:
    params: {c: card, from: support, x: cell}
    pre: [clear(c), on(c, from), cellfree(x)]
    add: [incell(c, x), clear(from)]
    del: [on(c, from), cellfree(x), clear(c)]
  sendfromfree:
    params: {c: card, x: cell, to: card}
    pre: [incell(c, x), clear(to), canstack(c, to)]
    add: [on(c, to), cellfree(x), clear(c)]
    del: [incell(c, x), clear(to)]
  sendfromfree_to_empty:
    params: {c: card, x: cell, to: base}
    pre: [incell(c, x), clear(to)]
    add: [on(c, to), cellfree(x), clear(c)]
    del: [incell(c, x), clear(to)]
  sendhome:
    params: {c: card, from: support, h: pile}
    pre: [clear(c), on(c, from), home(h), homesucc(h, c)]
    add: [home(c), clear(from)]
    del: [on(c, from), clear(c), home(h)]
  sendhome_from_free:
    params: {c: card, x: cell, h: pile}
    pre: [incell(c, x), home(h), homesucc(h, c)]
    add: [home(c), cellfree(x)]
    del: [incell(c, x), home(h)]
)";
  Atoms init, goal;
  for (int s = 0; s < suits; ++s) {
    init.add(std::string("home(home_") + suit_names[s] + ")");
    init.add(std::string("homesucc(home_") + suit_names[s] + ", " + card(s, 0) + ")");
    for (int v = 1; v < values; ++v) init.add("homesucc(" + card(s, v - 1) + ", " + card(s, v) + ")");
    goal.add("home(" + card(s, values - 1) + ")");
    for (int t = 0; t < suits; ++t)
      if ((s + t) % 2 == 1)
        for (int v = 0; v + 1 < values; ++v) init.add("canstack(" + card(s, v) + ", " + card(t, v + 1) + ")");
  }
  for (int x = 0; x < 4; ++x) init.add("cellfree(" + nm("cell", x) + ")");
  // Deal: shuffle, then round-robin onto the columns.
  std::vector<std::string> deck;
  for (int s = 0; s < suits; ++s)
    for (int v = 0; v < values; ++v) deck.push_back(card(s, v));
  for (std::size_t i = deck.size(); i-- > 1;) std::swap(deck[i], deck[rng.index_below(i + 1)]);
  std::vector<std::string> top;
  for (int c = 0; c < columns; ++c) top.push_back(nm("colbase", c));
  for (std::size_t i = 0; i < deck.size(); ++i) {
    auto& t = top[i % static_cast<std::size_t>(columns)];
    init.add("on(" + deck[i] + ", " + t + ")");
    t = deck[i];
  }
  for (const auto& t : top) init.add("clear(" + t + ")");
  return task(y, init, goal);
}

// The suite: `per_domain` instances of growing size per domain (seed = index).
inline std::vector<Instance> suite(int per_domain) {
  std::vector<Instance> out;
  const auto add = [&](const std::string& d, int size, std::uint64_t seed, std::string yaml) {
    out.push_back({d, d + "-" + std::to_string(size) + "-" + std::to_string(seed), size, std::move(yaml)});
  };
  for (int k = 0; k < per_domain; ++k) {
    const auto s = static_cast<std::uint64_t>(k);
    add("gripper", 4 + 2 * k, s, gripper_yaml(4 + 2 * k));
    add("logistics", 3 + 2 * k, s, logistics_yaml(3 + 2 * k, s));
    add("miconic", 3 + 2 * k, s, miconic_yaml(3 + 2 * k, s));
    add("driverlog", 2 + k, s, driverlog_yaml(2 + k, s));
    add("satellite", 3 + 2 * k, s, satellite_yaml(3 + 2 * k, s));
    add("visitall", 3 + k / 2, s, visitall_yaml(3 + k / 2, s));
    add("zenotravel", 3 + k, s, zenotravel_yaml(3 + k, s));
    add("blocksworld", 5 + 5 * k, s, planner::testing::blocksworld_yaml(5 + 5 * k, s));
    add("depot", 3 + k, s, depot_yaml(3 + k, s));
    add("storage", 2 + k, s, storage_yaml(2 + k, s));
    add("tpp", 3 + 2 * k, s, tpp_yaml(3 + 2 * k, s));
    add("freecell", 2 + k / 3, s, freecell_yaml(2 + k / 3, s));
  }
  return out;
}

}  // namespace btforge::bench
