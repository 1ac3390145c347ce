#include "btforge/sim/start_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

namespace btforge::sim::physics {

double SceneConfig::footprint_radius(int i) const {
  const auto& size = brick(i).size;
  return 0.5 * std::max(size[0], size[1]);
}

std::vector<StartPose> SceneConfig::start_layout() const {
  std::vector<StartPose> poses(bricks.size());
  std::vector<int> state(bricks.size(), 0);  // 0 unresolved, 1 resolving, 2 done
  std::function<void(std::size_t)> resolve = [&](std::size_t i) {
    if (state[i] != 0) return;  // done, or a cycle (parse_scene_config rejects those)
    state[i] = 1;
    const BrickConfig& b = bricks[i];
    StartPose& p = poses[i];
    const double h = b.size[2];
    if (b.start_brick >= 0) {
      const std::size_t below = bt::to_index(b.start_brick);
      resolve(below);
      const StartPose& q = poses[below];
      p = StartPose{q.x, q.y, q.z + 0.5 * (bricks[below].size[2] + h), q.yaw, b.start_brick, -1};
    } else if (b.start_place >= 0) {
      const PlaceConfig& spot = place(b.start_place);
      p = StartPose{spot.x, spot.y, table_height + 0.5 * h, spot.yaw, -1, b.start_place};
    } else {
      p = StartPose{b.x, b.y, table_height + 0.5 * h, b.yaw, -1, -1};
      // On a spot when within its tolerance (the on() test of btforge/sim/physics/predicates.cpp), else on
      // the table place.
      for (std::size_t k = 0; k < places.size() && p.on_place < 0; ++k) {
        const PlaceConfig& spot = places[k];
        if (spot.kind != PlaceKind::Spot) continue;
        const double tolerance = spot.tolerance > 0.0 ? spot.tolerance : tolerances.xy;
        const double yaw_tolerance = spot.yaw_tolerance > 0.0 ? spot.yaw_tolerance : tolerances.yaw;
        if (std::hypot(b.x - spot.x, b.y - spot.y) <= tolerance &&
            std::abs(std::remainder(b.yaw - spot.yaw, 3.14159265358979323846 / 2)) <= yaw_tolerance)
          p.on_place = static_cast<int>(k);
      }
      for (std::size_t k = 0; k < places.size() && p.on_place < 0; ++k)
        if (places[k].kind == PlaceKind::Table) p.on_place = static_cast<int>(k);
    }
    state[i] = 2;
  };
  for (std::size_t i = 0; i < bricks.size(); ++i) resolve(i);
  return poses;
}

double SceneConfig::tallest_start_stack() const {
  double top = 0.0;
  const auto layout = start_layout();
  for (std::size_t i = 0; i < layout.size(); ++i)
    top = std::max(top, layout[i].z + 0.5 * bricks[i].size[2] - table_height);
  return top;
}

double footprint_overlap(const Footprint& a, const Footprint& b) {
  const double ca = std::cos(a.yaw), sa = std::sin(a.yaw), cb = std::cos(b.yaw), sb = std::sin(b.yaw);
  const double axes[4][2] = {{ca, sa}, {-sa, ca}, {cb, sb}, {-sb, cb}};
  const double dx = b.x - a.x, dy = b.y - a.y;
  double depth = std::numeric_limits<double>::infinity();
  for (const auto& n : axes) {
    const double ra = a.half_x * std::abs(ca * n[0] + sa * n[1]) + a.half_y * std::abs(-sa * n[0] + ca * n[1]);
    const double rb = b.half_x * std::abs(cb * n[0] + sb * n[1]) + b.half_y * std::abs(-sb * n[0] + cb * n[1]);
    depth = std::min(depth, ra + rb - std::abs(dx * n[0] + dy * n[1]));
  }
  return depth;
}

Footprint footprint_of(const SceneConfig& c, int brick, double x, double y, double yaw) {
  const auto& size = c.brick(brick).size;
  return Footprint{x, y, 0.5 * size[0], 0.5 * size[1], yaw};
}

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", 1000.0 * metres);
  return buf;
}

std::string literal_name(const model::Domain& domain, const model::Atom& atom) {
  std::string name = domain.predicate(atom.predicate).name + "(";
  for (std::size_t i = 0; i < atom.args.size(); ++i) name += (i ? "," : "") + domain.object(atom.args[i]).name;
  return name + ")";
}

std::string where(const model::SourceLoc& l) {
  return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

}  // namespace

void check_spots_apart(SectionReader& r, const SceneConfig& c, const PlaceConfig& earlier, const PlaceConfig& later,
                       const YAML::Node& key) {
  const double apart = std::hypot(earlier.x - later.x, earlier.y - later.y);
  const double tolerance = std::max(earlier.tolerance > 0.0 ? earlier.tolerance : c.tolerances.xy,
                                    later.tolerance > 0.0 ? later.tolerance : c.tolerances.xy);
  const std::string both = "spots '" + earlier.name + "' and '" + later.name + "' ";
  if (apart <= tolerance) {
    r.error(key, both + "coincide (centres " + mm(apart) + " apart, tolerance " + mm(tolerance) +
                     "): a brick on one is on both");
    return;
  }
  if (c.bricks.empty()) return;
  int smallest = 0;
  for (int i = 1; i < static_cast<int>(c.bricks.size()); ++i)
    if (c.footprint_radius(i) < c.footprint_radius(smallest)) smallest = i;
  const double depth = footprint_overlap(footprint_of(c, smallest, earlier.x, earlier.y, earlier.yaw),
                                         footprint_of(c, smallest, later.x, later.y, later.yaw));
  if (depth > 1e-9)
    r.error(key, both + "overlap (centres " + mm(apart) + " apart): bricks '" + c.brick(smallest).name +
                     "' on both would overlap by " + mm(depth));
}

void resolve_start_layout(SectionReader& r, SceneConfig& c, const std::set<model::ObjectId>& declared,
                          const std::vector<std::optional<StartOn>>& on, const std::vector<YAML::Node>& keys,
                          const std::vector<std::optional<YAML::Node>>& homes) {
  const std::size_t n = c.bricks.size();
  const model::Domain& domain = r.domain();
  bool has_table = false;
  for (const auto& p : c.places) has_table = has_table || p.kind == PlaceKind::Table;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (!on[i]) continue;
    BrickConfig& b = c.bricks[i];
    const std::string& support = on[i]->support;
    const auto id = domain.find_object(support);
    const int brick = id ? c.brick_index(*id) : -1;
    const int place = id ? c.place_index(*id) : -1;
    if (brick == static_cast<int>(i)) {
      r.error(on[i]->node, "brick '" + b.name + "' cannot start on itself");
      ok = false;
    } else if (brick >= 0) {
      b.start_brick = brick;
    } else if (b.start_pressed) {
      r.error(*on[i]->pressed, "brick '" + b.name + "' starts on '" + support +
                                   "', not on a brick: only a brick on a brick can start pressed");
      ok = false;
    } else if (place >= 0 && c.place(place).kind == PlaceKind::Spot) {
      b.start_place = place;
    } else if (id && place < 0 && declared.count(*id)) {
      ok = false;  // declared, but its entry has an error (reported there)
    } else if (place >= 0) {
      r.error(on[i]->node, "brick '" + b.name + "' starts on the table place '" + support +
                               "': give its table pose as start: [x, y, yaw_deg] instead");
      ok = false;
    } else {
      r.error(on[i]->node, "brick '" + b.name + "' starts on '" + support +
                               "', which is neither a brick in physics.bricks nor a spot in physics.places");
      ok = false;
    }
    if (has_table && !homes[i]) {
      r.error(keys[i], "brick '" + b.name + "' starts on '" + support +
                           "': give it home: [x, y, yaw_deg], its table pose (where place(" + b.name +
                           ", <table>) and knocks put it)");
      ok = false;
    }
  }
  if (!ok) return;
  // One brick per support, and no cycle (a on b on a).
  std::map<std::pair<int, int>, std::size_t> first_on;  // (brick, place) -> the first brick on it
  std::vector<bool> reported(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const BrickConfig& b = c.bricks[i];
    if (b.start_brick < 0 && b.start_place < 0) continue;
    const auto support = std::make_pair(b.start_brick, b.start_place);
    const auto [it, fresh] = first_on.emplace(support, i);
    if (!fresh) {
      r.error(on[i]->node,
              "bricks '" + c.bricks[it->second].name + "' and '" + b.name + "' both start on '" + on[i]->support + "'");
      ok = false;
    }
    std::size_t at = i;
    std::string chain = b.name;
    for (std::size_t step = 0; step <= n && c.bricks[at].start_brick >= 0; ++step) {
      at = bt::to_index(c.bricks[at].start_brick);
      chain += " on " + c.bricks[at].name;
      if (at == i) {
        if (!reported[i]) r.error(on[i]->node, "the start layout has a cycle: " + chain);
        for (std::size_t k = i;;) {  // one error per cycle
          reported[k] = true;
          k = bt::to_index(c.bricks[k].start_brick);
          if (k == i) break;
        }
        ok = false;
        break;
      }
    }
  }
  if (!ok) return;
  // No two bricks overlap at the start, and no two table poses overlap (place(x, table) would
  // find its pose occupied).
  const std::vector<StartPose> layout = c.start_layout();
  for (std::size_t j = 0; j < n; ++j) {
    bool overlapping = false;            // one error per brick: a stack written as coordinates is one mistake per brick
    for (std::size_t i = j; i-- > 0;) {  // the nearest brick before it first: the one it was meant to stand on
      const int bi = static_cast<int>(i), bj = static_cast<int>(j);
      const double apart = std::hypot(layout[i].x - layout[j].x, layout[i].y - layout[j].y);
      const double depth = footprint_overlap(footprint_of(c, bi, layout[i].x, layout[i].y, layout[i].yaw),
                                             footprint_of(c, bj, layout[j].x, layout[j].y, layout[j].yaw));
      const double overlap_z = 0.5 * (c.bricks[i].size[2] + c.bricks[j].size[2]) - std::abs(layout[i].z - layout[j].z);
      if (depth > 1e-9 && overlap_z > 1e-9) {
        if (overlapping) continue;
        overlapping = true;
        std::string hint;
        // Coordinates put every brick flat on the table: standing one on another is written by name.
        if (!on[i] && !on[j])
          hint = "; to stand '" + c.bricks[j].name + "' on '" + c.bricks[i].name + "', write " + c.bricks[j].name +
                 ": {start: {on: " + c.bricks[i].name + "}, home: [x, y, yaw_deg]} (home: its table pose)";
        r.error(keys[j], "bricks '" + c.bricks[i].name + "' and '" + c.bricks[j].name +
                             "' overlap at the start (centres " + mm(apart) + " apart, footprints overlap by " +
                             mm(depth) + ")" + hint);
        continue;
      }
      if (overlapping) continue;
      const bool flat_i = !on[i], flat_j = !on[j];
      if (!has_table || (flat_i && flat_j)) continue;
      const BrickConfig &hi = c.bricks[i], &hj = c.bricks[j];
      const double home_apart = std::hypot(hi.x - hj.x, hi.y - hj.y);
      const double home_depth =
          footprint_overlap(footprint_of(c, bi, hi.x, hi.y, hi.yaw), footprint_of(c, bj, hj.x, hj.y, hj.yaw));
      if (home_depth > 1e-9)
        r.error(homes[j] ? *homes[j] : keys[j], "the table poses of bricks '" + c.bricks[i].name + "' and '" +
                                                    c.bricks[j].name + "' overlap (" + mm(home_apart) +
                                                    " apart, footprints overlap by " + mm(home_depth) +
                                                    "): placing one on the table would find it occupied");
    }
  }
  // A table pose is on a spot or clear of it: a brick half on a spot is on neither, and place()
  // onto the spot would find it occupied at run time.
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, c.footprint_radius(static_cast<int>(i)));
  for (std::size_t i = 0; i < n; ++i) {
    if (on[i] && !homes[i]) continue;  // no table pose (the domain has no table place)
    for (const PlaceConfig& spot : c.places) {
      if (spot.kind != PlaceKind::Spot) continue;
      const double apart = std::hypot(c.bricks[i].x - spot.x, c.bricks[i].y - spot.y);
      const double tolerance = spot.tolerance > 0.0 ? spot.tolerance : c.tolerances.xy;
      const double clear = c.footprint_radius(static_cast<int>(i)) + largest;
      if (apart > tolerance && apart < clear - 1e-9)
        r.error(homes[i] ? *homes[i] : keys[i], "the table pose of brick '" + c.bricks[i].name + "' is " + mm(apart) +
                                                    " from spot '" + spot.name + "': on it needs at most " +
                                                    mm(tolerance) + ", clear of it at least " + mm(clear));
    }
  }
}

// Every init literal whose predicate is bound to a geometric test must hold in the start layout,
// and every brick's support must be an on() literal of init: an error naming the literal and the
// brick otherwise. (PhysicsWorld::create checks the init literals once more on the built scene.)
void check_init_against_layout(SectionReader& r, const SceneConfig& c) {
  const model::Domain& domain = r.domain();
  const std::vector<StartPose> layout = c.start_layout();
  // The object a brick starts on: a brick, a spot or the table place (-1: none declared).
  auto support_of = [&](std::size_t i) -> model::ObjectId {
    if (layout[i].on_brick >= 0) return c.brick(layout[i].on_brick).object;
    if (layout[i].on_place >= 0) return c.place(layout[i].on_place).object;
    return -1;
  };
  auto starts = [&](std::size_t i) {
    const BrickConfig& b = c.bricks[i];
    const model::ObjectId s = support_of(i);
    std::string text = b.name + " starts ";
    if (layout[i].on_brick >= 0 || (layout[i].on_place >= 0 && c.place(layout[i].on_place).kind == PlaceKind::Spot))
      text += "on " + domain.object(s).name;
    else
      text += "on the table at [" + number_text(b.x) + ", " + number_text(b.y) + "]";
    return text + " (physics.bricks." + b.name + " at " + where(b.loc) + ")";
  };
  std::vector<bool> misplaced(layout.size(), false);  // an init on() of the brick does not hold
  for (const model::Atom& atom : domain.init) {
    const PredicateBinding* binding = c.predicate_binding(atom.predicate);
    if (!binding) continue;
    const std::string head = "init literal " + literal_name(domain, atom) + " does not hold in the start layout: ";
    const int x = atom.args.empty() ? -1 : c.brick_index(atom.args[0]);
    switch (binding->test) {
      case GeometricTest::On: {
        if (x < 0 || atom.args.size() != 2) break;
        if (support_of(bt::to_index(x)) != atom.args[1]) {
          r.error_at(atom.loc, head + starts(bt::to_index(x)));
          misplaced[bt::to_index(x)] = true;
        }
        break;
      }
      case GeometricTest::Clear: {
        if (atom.args.empty()) break;
        const int p = c.place_index(atom.args[0]);
        if (p >= 0 && c.place(p).kind == PlaceKind::Table) break;  // always clear
        for (std::size_t i = 0; i < layout.size(); ++i)
          if (support_of(i) == atom.args[0]) r.error_at(atom.loc, head + starts(i));
        break;
      }
      case GeometricTest::Holding: r.error_at(atom.loc, head + "every brick starts out of the hand"); break;
      case GeometricTest::Pressed:
        if (x >= 0 && !c.brick(x).start_pressed)
          r.error_at(atom.loc, head + c.brick(x).name +
                                   " starts with its studs apart (start: {on: BRICK, pressed: true} merges them)");
        break;
      case GeometricTest::HandEmpty: break;
    }
  }
  // The other way: where each brick starts is an on() literal of init (reported above already
  // when init puts the brick elsewhere).
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const model::ObjectId s = support_of(i);
    if (s < 0 || misplaced[i]) continue;
    for (const PredicateBinding& binding : c.predicates) {
      if (binding.test != GeometricTest::On) continue;
      const auto& params = domain.predicate(binding.predicate).params;
      auto typed = [&](std::size_t k, model::ObjectId o) {
        const auto& objects = domain.type(params[k]).objects;
        return std::find(objects.begin(), objects.end(), o) != objects.end();
      };
      if (!typed(0, c.bricks[i].object) || !typed(1, s)) continue;
      model::Atom atom;
      atom.predicate = binding.predicate;
      atom.args = {c.bricks[i].object, s};
      if (std::find(domain.init.begin(), domain.init.end(), atom) == domain.init.end())
        r.error_at(c.bricks[i].loc, "brick " + starts(i) + ", but init has no " + literal_name(domain, atom));
    }
    if (!c.bricks[i].start_pressed) continue;
    for (const PredicateBinding& binding : c.predicates) {
      if (binding.test != GeometricTest::Pressed) continue;
      model::Atom atom;
      atom.predicate = binding.predicate;
      atom.args = {c.bricks[i].object};
      if (std::find(domain.init.begin(), domain.init.end(), atom) == domain.init.end())
        r.error_at(c.bricks[i].loc,
                   "brick " + c.bricks[i].name + " starts pressed, but init has no " + literal_name(domain, atom));
    }
  }
}

PerBrick<GoalSupport> goal_supports(const SceneConfig& c, const model::Domain& domain) {
  PerBrick<GoalSupport> out(c.bricks.size());
  for (const model::Atom& atom : domain.goal) {
    const PredicateBinding* binding = c.predicate_binding(atom.predicate);
    if (!binding || binding->test != GeometricTest::On || atom.args.size() != 2) continue;
    const int x = c.brick_index(atom.args[0]);
    if (x >= 0) out[x] = GoalSupport{c.brick_index(atom.args[1]), c.place_index(atom.args[1])};
  }
  return out;
}

// The grasp point's transit height: the tallest stack of the start layout or of the goal's
// on(brick, brick) chains (below a brick the goal does not place: what it starts on), plus the
// tallest brick (the carried one), must pass below it. Unless given, it is that plus
// gripper.approach_clearance; a given one that is lower is an error.
void derive_carry_height(SectionReader& r, SceneConfig& c, const std::optional<YAML::Node>& given) {
  const std::size_t n = c.bricks.size();
  const PerBrick<GoalSupport> goal = goal_supports(c, r.domain());
  const std::vector<StartPose> layout = c.start_layout();
  double tallest = c.tallest_start_stack();
  std::string stack = "the start layout's";
  for (std::size_t i = 0; i < n; ++i) {
    double height = 0.0;
    std::string names;
    int at = static_cast<int>(i);
    for (std::size_t step = 0; at >= 0 && step < n; ++step) {  // a cyclic goal ends after n
      height += c.brick_height(at);
      names = c.brick(at).name + (names.empty() ? "" : ", ") + names;
      // Below a brick the goal says nothing about is where it starts (it need not move).
      at = goal[at].said() ? goal[at].brick : layout[bt::to_index(at)].on_brick;
    }
    if (height > tallest + 1e-12) {
      tallest = height;
      stack = "the goal's (" + names + ")";
    }
  }
  double carried = 0.0;
  for (const auto& b : c.bricks) carried = std::max(carried, b.size[2]);
  const double needed = tallest + carried;
  if (!given) {
    c.gripper.carry_height = needed + c.gripper.approach_clearance;
    return;
  }
  if (c.gripper.carry_height < needed - 1e-12) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "physics.gripper.carry_height %.3f m is too low: %s tallest stack is %.3f m high and the carried "
                  "brick %.3f m, so it must be at least %.3f m (leave it out to derive %.3f m)",
                  c.gripper.carry_height, stack.c_str(), tallest, carried, needed,
                  needed + c.gripper.approach_clearance);
    r.error(*given, buf);
  }
}

}  // namespace btforge::sim::physics
