#include "sim/physics/scene_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace btforge::sim::physics {

const char* to_string(GeometricTest test) {
  switch (test) {
    case GeometricTest::On: return "on";
    case GeometricTest::Clear: return "clear";
    case GeometricTest::Holding: return "holding";
    case GeometricTest::HandEmpty: return "hand_empty";
    case GeometricTest::Pressed: return "pressed";
  }
  return "?";
}

const char* to_string(SkillKind skill) {
  switch (skill) {
    case SkillKind::Pick: return "pick";
    case SkillKind::Place: return "place";
    case SkillKind::Press: return "press";
  }
  return "?";
}

int SceneConfig::brick_index(model::ObjectId object) const {
  for (std::size_t i = 0; i < bricks.size(); ++i)
    if (bricks[i].object == object) return static_cast<int>(i);
  return -1;
}

int SceneConfig::place_index(model::ObjectId object) const {
  for (std::size_t i = 0; i < places.size(); ++i)
    if (places[i].object == object) return static_cast<int>(i);
  return -1;
}

const PredicateBinding* SceneConfig::predicate_binding(model::PredicateId predicate) const {
  for (const auto& b : predicates)
    if (b.predicate == predicate) return &b;
  return nullptr;
}

const ActionBinding* SceneConfig::action_binding(int template_index) const {
  for (const auto& b : actions)
    if (b.template_index == template_index) return &b;
  return nullptr;
}

double SceneConfig::footprint_radius(int i) const {
  const auto& size = bricks[static_cast<std::size_t>(i)].size;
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
      const auto below = static_cast<std::size_t>(b.start_brick);
      resolve(below);
      const StartPose& q = poses[below];
      p = StartPose{q.x, q.y, q.z + 0.5 * (bricks[below].size[2] + h), q.yaw, b.start_brick, -1};
    } else if (b.start_place >= 0) {
      const PlaceConfig& spot = places[static_cast<std::size_t>(b.start_place)];
      p = StartPose{spot.x, spot.y, table_height + 0.5 * h, spot.yaw, -1, b.start_place};
    } else {
      p = StartPose{b.x, b.y, table_height + 0.5 * h, b.yaw, -1, -1};
      // On a spot when within its tolerance (the on() test of sim/physics/predicates.cpp), else on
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

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Reads the section with locations; collects diagnostics instead of throwing.
class SectionReader {
 public:
  SectionReader(const model::Domain& domain, std::vector<model::Diagnostic>& diagnostics)
      : domain_(domain), diagnostics_(diagnostics) {}

  model::SourceLoc loc(const YAML::Node& node) const {
    model::SourceLoc l;
    l.file = domain_.file;
    try {
      const YAML::Mark mark = node.Mark();
      if (mark.line >= 0) {
        l.line = mark.line + 1;
        l.column = mark.column + 1;
      }
    } catch (const std::exception&) {
      // An invalid node has no mark: leave the location at the file.
    }
    return l;
  }

  void error_at(model::SourceLoc loc, const std::string& message) {
    if (loc.file.empty()) loc.file = domain_.file;
    diagnostics_.push_back({model::Severity::Error, loc, message});
  }

  void error(const YAML::Node& node, const std::string& message) {
    diagnostics_.push_back({model::Severity::Error, loc(node), message});
  }

  // Calls `visit(key, value)` for each entry of a map node; entries whose key is not in
  // `allowed` (when non-empty) are reported as unknown.
  bool for_each(const YAML::Node& map, const std::string& what, const std::set<std::string>& allowed,
                const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& visit) {
    if (!map.IsMap()) {
      error(map, what + " must be a map");
      return false;
    }
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        error(key, what + ": keys must be names");
        continue;
      }
      const std::string name = key.as<std::string>();
      if (!allowed.empty() && allowed.count(name) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(key, "unknown key '" + name + "' in " + what + " (expected one of: " + list + ")");
        continue;
      }
      visit(name, key, it->second);
    }
    return true;
  }

  bool number(const YAML::Node& node, const std::string& what, double& out, double min, double max) {
    double value = 0.0;
    try {
      if (!node.IsScalar()) throw std::runtime_error("not a scalar");
      value = node.as<double>();
    } catch (const std::exception&) {
      error(node, what + " must be a number");
      return false;
    }
    if (!std::isfinite(value) || value < min || value > max) {
      error(node, what + " must be in [" + fmt(min) + ", " + fmt(max) + "], got " + node.as<std::string>());
      return false;
    }
    out = value;
    return true;
  }

  bool whole_number(const YAML::Node& node, const std::string& what, int& out, int min, int max) {
    double value = 0.0;
    if (!number(node, what, value, min, max)) return false;
    if (value != std::floor(value)) {
      error(node, what + " must be a whole number, got " + node.as<std::string>());
      return false;
    }
    out = static_cast<int>(value);
    return true;
  }

  bool numbers(const YAML::Node& node, const std::string& what, std::size_t count, std::vector<double>& out) {
    if (!node.IsSequence() || node.size() != count) {
      error(node, what + " must be a list of " + std::to_string(count) + " numbers");
      return false;
    }
    out.assign(count, 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) ok = number(node[i], what, out[i], -1e6, 1e6) && ok;
    return ok;
  }

  bool text(const YAML::Node& node, const std::string& what, std::string& out) {
    if (!node.IsScalar()) {
      error(node, what + " must be a name");
      return false;
    }
    out = node.as<std::string>();
    return true;
  }

  const model::Domain& domain() const { return domain_; }

 private:
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  const model::Domain& domain_;
  std::vector<model::Diagnostic>& diagnostics_;
};

struct NumberField {
  double* target;
  double min, max;
  double scale = 1.0;  // file unit -> SI (degrees -> radians)
};

void read_numbers(SectionReader& r, const YAML::Node& map, const std::string& what,
                  const std::map<std::string, NumberField>& fields) {
  std::set<std::string> allowed;
  for (const auto& [name, field] : fields) allowed.insert(name);
  r.for_each(map, what, allowed, [&](const std::string& name, const YAML::Node&, const YAML::Node& value) {
    const NumberField& f = fields.at(name);
    double v = 0.0;
    if (r.number(value, what + "." + name, v, f.min, f.max)) *f.target = v * f.scale;
  });
}

// A brick's size [x, y, z] in m, each side in (0.002, 1].
void read_size(SectionReader& r, const YAML::Node& node, const std::string& what, std::array<double, 3>& out) {
  std::vector<double> s;
  if (!r.numbers(node, what, 3, s)) return;
  for (double side : s)
    if (side <= 0.002 || side > 1.0) {
      r.error(node, what + " must be between 0.002 and 1 m per side");
      return;
    }
  out = {s[0], s[1], s[2]};
}

// A stacked start names its support, resolved once every brick and place is known.
struct StartOn {
  std::string support;
  YAML::Node node;
  std::optional<YAML::Node> pressed;  // `pressed: true`
};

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

// Resolves the bricks' `start: {on: NAME}` and checks the start layout: supports exist, no cycle,
// one brick per support, no two bricks overlap, and a table pose (home:) for every stacked brick
// when the domain has a table place.
void resolve_start_layout(SectionReader& r, SceneConfig& c, const std::vector<std::optional<StartOn>>& on,
                          const std::vector<YAML::Node>& keys, const std::vector<std::optional<YAML::Node>>& homes) {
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
    } else if (place >= 0 && c.places[static_cast<std::size_t>(place)].kind == PlaceKind::Spot) {
      b.start_place = place;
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
      r.error(on[i]->node, "bricks '" + c.bricks[it->second].name + "' and '" + b.name + "' both start on '" +
                               on[i]->support + "'");
      ok = false;
    }
    std::size_t at = i;
    std::string chain = b.name;
    for (std::size_t step = 0; step <= n && c.bricks[at].start_brick >= 0; ++step) {
      at = static_cast<std::size_t>(c.bricks[at].start_brick);
      chain += " on " + c.bricks[at].name;
      if (at == i) {
        if (!reported[i]) r.error(on[i]->node, "the start layout has a cycle: " + chain);
        for (std::size_t k = i;;) {  // one error per cycle
          reported[k] = true;
          k = static_cast<std::size_t>(c.bricks[k].start_brick);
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
    for (std::size_t i = 0; i < j; ++i) {
      const double reach = c.footprint_radius(static_cast<int>(i)) + c.footprint_radius(static_cast<int>(j));
      const double apart = std::hypot(layout[i].x - layout[j].x, layout[i].y - layout[j].y);
      const double overlap_z = 0.5 * (c.bricks[i].size[2] + c.bricks[j].size[2]) - std::abs(layout[i].z - layout[j].z);
      if (apart < reach - 1e-9 && overlap_z > 1e-9) {
        r.error(keys[j], "bricks '" + c.bricks[i].name + "' and '" + c.bricks[j].name +
                             "' overlap at the start (centres " + mm(apart) + " apart, footprints need " + mm(reach) +
                             ")");
        continue;
      }
      const bool flat_i = !on[i], flat_j = !on[j];
      if (!has_table || (flat_i && flat_j)) continue;
      const double home_apart = std::hypot(c.bricks[i].x - c.bricks[j].x, c.bricks[i].y - c.bricks[j].y);
      if (home_apart < reach - 1e-9)
        r.error(homes[j] ? *homes[j] : keys[j], "the table poses of bricks '" + c.bricks[i].name + "' and '" +
                                                   c.bricks[j].name + "' overlap (" + mm(home_apart) + " apart, need " +
                                                   mm(reach) + "): placing one on the table would find it occupied");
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
        r.error(homes[i] ? *homes[i] : keys[i],
                "the table pose of brick '" + c.bricks[i].name + "' is " + mm(apart) + " from spot '" + spot.name +
                    "': on it needs at most " + mm(tolerance) + ", clear of it at least " + mm(clear));
    }
  }
}

std::string literal_name(const model::Domain& domain, const model::Atom& atom) {
  std::string name = domain.predicates[static_cast<std::size_t>(atom.predicate)].name + "(";
  for (std::size_t i = 0; i < atom.args.size(); ++i)
    name += (i ? "," : "") + domain.objects[static_cast<std::size_t>(atom.args[i])].name;
  return name + ")";
}

std::string where(const model::SourceLoc& l) {
  return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

// Every init literal whose predicate is bound to a geometric test must hold in the start layout,
// and every brick's support must be an on() literal of init: an error naming the literal and the
// brick otherwise. (PhysicsWorld::create checks the init literals once more on the built scene.)
void check_init_against_layout(SectionReader& r, const SceneConfig& c) {
  const model::Domain& domain = r.domain();
  const std::vector<StartPose> layout = c.start_layout();
  // The object a brick starts on: a brick, a spot or the table place (-1: none declared).
  auto support_of = [&](std::size_t i) -> model::ObjectId {
    if (layout[i].on_brick >= 0) return c.bricks[static_cast<std::size_t>(layout[i].on_brick)].object;
    if (layout[i].on_place >= 0) return c.places[static_cast<std::size_t>(layout[i].on_place)].object;
    return -1;
  };
  auto starts = [&](std::size_t i) {
    const BrickConfig& b = c.bricks[i];
    const model::ObjectId s = support_of(i);
    std::string text = b.name + " starts ";
    if (layout[i].on_brick >= 0 || (layout[i].on_place >= 0 && c.places[static_cast<std::size_t>(layout[i].on_place)].kind == PlaceKind::Spot))
      text += "on " + domain.objects[static_cast<std::size_t>(s)].name;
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
        if (support_of(static_cast<std::size_t>(x)) != atom.args[1]) {
          r.error_at(atom.loc, head + starts(static_cast<std::size_t>(x)));
          misplaced[static_cast<std::size_t>(x)] = true;
        }
        break;
      }
      case GeometricTest::Clear: {
        if (atom.args.empty()) break;
        const int p = c.place_index(atom.args[0]);
        if (p >= 0 && c.places[static_cast<std::size_t>(p)].kind == PlaceKind::Table) break;  // always clear
        for (std::size_t i = 0; i < layout.size(); ++i)
          if (support_of(i) == atom.args[0]) r.error_at(atom.loc, head + starts(i));
        break;
      }
      case GeometricTest::Holding:
        r.error_at(atom.loc, head + "every brick starts out of the hand");
        break;
      case GeometricTest::Pressed:
        if (x >= 0 && !c.bricks[static_cast<std::size_t>(x)].start_pressed)
          r.error_at(atom.loc, head + c.bricks[static_cast<std::size_t>(x)].name +
                                   " starts with its studs apart (start: {on: BRICK, pressed: true} merges them)");
        break;
      case GeometricTest::HandEmpty:
        break;
    }
  }
  // The other way: where each brick starts is an on() literal of init (reported above already
  // when init puts the brick elsewhere).
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const model::ObjectId s = support_of(i);
    if (s < 0 || misplaced[i]) continue;
    for (const PredicateBinding& binding : c.predicates) {
      if (binding.test != GeometricTest::On) continue;
      const auto& params = domain.predicates[static_cast<std::size_t>(binding.predicate)].params;
      auto typed = [&](std::size_t k, model::ObjectId o) {
        const auto& objects = domain.types[static_cast<std::size_t>(params[k])].objects;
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
        r.error_at(c.bricks[i].loc, "brick " + c.bricks[i].name + " starts pressed, but init has no " +
                                        literal_name(domain, atom));
    }
  }
}

// The grasp point's transit height: the tallest stack of the start layout or of the goal's
// on(brick, brick) chains, plus the tallest brick (the carried one) must pass below it. Unless
// given, it is that plus gripper.approach_clearance; a given one that is lower is an error.
void derive_carry_height(SectionReader& r, SceneConfig& c, const std::optional<YAML::Node>& given) {
  const model::Domain& domain = r.domain();
  const std::size_t n = c.bricks.size();
  std::vector<int> goal_below(n, -1);
  for (const model::Atom& atom : domain.goal) {
    const PredicateBinding* binding = c.predicate_binding(atom.predicate);
    if (!binding || binding->test != GeometricTest::On || atom.args.size() != 2) continue;
    const int x = c.brick_index(atom.args[0]), y = c.brick_index(atom.args[1]);
    if (x >= 0 && y >= 0) goal_below[static_cast<std::size_t>(x)] = y;
  }
  double tallest = c.tallest_start_stack();
  std::string stack = "the start layout's";
  for (std::size_t i = 0; i < n; ++i) {
    double height = 0.0;
    std::string names;
    int at = static_cast<int>(i);
    for (std::size_t step = 0; at >= 0 && step < n; ++step) {  // a cyclic goal ends after n
      height += c.brick_height(at);
      names = c.bricks[static_cast<std::size_t>(at)].name + (names.empty() ? "" : ", ") + names;
      at = goal_below[static_cast<std::size_t>(at)];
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

std::optional<GeometricTest> test_named(const std::string& name) {
  for (GeometricTest t : {GeometricTest::On, GeometricTest::Clear, GeometricTest::Holding, GeometricTest::HandEmpty,
                          GeometricTest::Pressed})
    if (name == to_string(t)) return t;
  return std::nullopt;
}

std::optional<SkillKind> skill_named(const std::string& name) {
  for (SkillKind s : {SkillKind::Pick, SkillKind::Place, SkillKind::Press})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

}  // namespace

SceneConfigResult parse_scene_config(const model::Domain& domain) {
  SceneConfigResult result;
  auto& diags = result.diagnostics;
  SectionReader r(domain, diags);
  const YAML::Node& section = domain.physics;
  if (!section || section.IsNull()) {
    diags.push_back({model::Severity::Error, {domain.file, 0, 0},
                     "the domain has no physics: section (needed by the physics world)"});
    return result;
  }
  SceneConfig c;
  YAML::Node bricks_node, places_node, predicates_node, actions_node;

  r.for_each(section, "physics", {"brick", "table", "contact", "gripper", "integrator", "tolerances", "bricks",
                                  "places", "predicates", "actions"},
             [&](const std::string& key, const YAML::Node&, const YAML::Node& value) {
               if (key == "brick") {
                 r.for_each(value, "physics.brick", {"size", "mass"},
                            [&](const std::string& k, const YAML::Node&, const YAML::Node& v) {
                              if (k == "mass") {
                                r.number(v, "physics.brick.mass", c.brick_mass, 1e-4, 10.0);
                              } else {
                                read_size(r, v, "physics.brick.size", c.brick_size);
                              }
                            });
               } else if (key == "table") {
                 read_numbers(r, value, "physics.table", {{"height", {&c.table_height, -10.0, 10.0}}});
               } else if (key == "contact") {
                 auto& k = c.contact;
                 read_numbers(r, value, "physics.contact",
                              {{"stiffness", {&k.stiffness, 1.0, 1e9}},
                               {"damping_ratio", {&k.damping_ratio, 0.0, 10.0}},
                               {"friction", {&k.friction, 0.0, 5.0}},
                               {"transition_velocity", {&k.transition_velocity, 1e-6, 1.0}},
                               {"damping_depth", {&k.damping_depth, 1e-9, 1e-2}}});
               } else if (key == "gripper") {
                 auto& g = c.gripper;
                 read_numbers(r, value, "physics.gripper",
                              {{"mass", {&g.mass, 0.01, 100.0}},
                               {"stiffness", {&g.stiffness, 1.0, 1e7}},
                               {"speed", {&g.speed, 1e-3, 5.0}},
                               {"min_motion_seconds", {&g.min_motion_seconds, 0.01, 100.0}},
                               {"carry_height", {&g.carry_height, 0.0, 10.0}},
                               {"approach_clearance", {&g.approach_clearance, 0.0, 1.0}},
                               {"release_height", {&g.release_height, 0.0, 0.05}},
                               {"grasp_stiffness", {&g.grasp_stiffness, 1.0, 1e9}},
                               {"grasp_damping_ratio", {&g.grasp_damping_ratio, 0.0, 10.0}},
                               {"press_force", {&g.press_force, 0.0, 1000.0}},
                               {"press_hold", {&g.press_hold, 0.0, 10.0}},
                               {"timeout", {&g.timeout, 0.1, 1000.0}}});
               } else if (key == "integrator") {
                 auto& in = c.integrator;
                 r.for_each(value, "physics.integrator",
                            {"method", "accuracy", "fixed_step", "fast_step", "fast_speed", "sleep_speed",
                             "max_steps_per_tick", "max_cpu_seconds"},
                            [&](const std::string& k, const YAML::Node&, const YAML::Node& v) {
                              if (k == "method") {
                                std::string m;
                                if (!r.text(v, "physics.integrator.method", m)) return;
                                if (m == "cpodes")
                                  in.method = IntegratorMethod::CPodes;
                                else if (m == "rkm")
                                  in.method = IntegratorMethod::RungeKuttaMerson;
                                else
                                  r.error(v, "physics.integrator.method must be cpodes or rkm, got '" + m + "'");
                              } else if (k == "accuracy") {
                                r.number(v, "physics.integrator.accuracy", in.accuracy, 1e-8, 0.5);
                              } else if (k == "fixed_step") {
                                r.number(v, "physics.integrator.fixed_step", in.fixed_step, 0.0, 0.1);
                              } else if (k == "fast_step") {
                                r.number(v, "physics.integrator.fast_step", in.fast_step, 1e-5, 0.1);
                              } else if (k == "fast_speed") {
                                r.number(v, "physics.integrator.fast_speed", in.fast_speed, 0.0, 10.0);
                              } else if (k == "sleep_speed") {
                                r.number(v, "physics.integrator.sleep_speed", in.sleep_speed, 0.0, 1.0);
                              } else if (k == "max_cpu_seconds") {
                                r.number(v, "physics.integrator.max_cpu_seconds", in.max_cpu_seconds, 0.01, 1e6);
                              } else {
                                r.whole_number(v, "physics.integrator.max_steps_per_tick", in.max_steps_per_tick, 10,
                                               100000000);
                              }
                            });
               } else if (key == "tolerances") {
                 auto& t = c.tolerances;
                 read_numbers(r, value, "physics.tolerances",
                              {{"xy", {&t.xy, 1e-6, 0.1}},
                               {"z", {&t.z, 1e-6, 0.1}},
                               {"yaw_deg", {&t.yaw, 0.01, 45.0, kDegree}},
                               {"tilt_deg", {&t.tilt, 0.01, 45.0, kDegree}},
                               {"reach", {&t.reach, 1e-6, 0.1}},
                               {"grasp", {&t.grasp, 1e-5, 0.1}},
                               {"press_capture", {&t.press_capture, 1e-5, 0.1}}});
               } else if (key == "bricks") {
                 bricks_node = value;
               } else if (key == "places") {
                 places_node = value;
               } else if (key == "predicates") {
                 predicates_node = value;
               } else {
                 actions_node = value;
               }
             });

  // Objects: every brick and every place by name, each declared once.
  std::set<model::ObjectId> declared;
  auto object_named = [&](const YAML::Node& key, const std::string& name) -> std::optional<model::ObjectId> {
    auto id = domain.find_object(name);
    if (!id) {
      r.error(key, "'" + name + "' is not an object of domain " + domain.name);
      return std::nullopt;
    }
    if (!declared.insert(*id).second) {
      r.error(key, "'" + name + "' is declared twice in the physics section");
      return std::nullopt;
    }
    return id;
  };
  std::vector<std::optional<StartOn>> start_on;
  std::vector<YAML::Node> brick_keys;
  std::vector<std::optional<YAML::Node>> home_nodes;
  if (!bricks_node) {
    r.error(section, "physics: needs a bricks: map (name: {start: [x, y, yaw_deg]})");
  } else {
    r.for_each(bricks_node, "physics.bricks", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
      auto id = object_named(key, name);
      if (!id) return;
      BrickConfig b;
      b.object = *id;
      b.name = name;
      b.size = c.brick_size;
      b.mass = c.brick_mass;
      b.loc = r.loc(key);
      const std::string what = "physics.bricks." + name;
      bool has_start = false;
      std::optional<StartOn> on;
      std::optional<YAML::Node> home;
      r.for_each(v, what, {"start", "home", "size", "mass"},
                 [&](const std::string& k, const YAML::Node&, const YAML::Node& f) {
        std::vector<double> p;
        if (k == "size") {
          read_size(r, f, what + ".size", b.size);
        } else if (k == "mass") {
          r.number(f, what + ".mass", b.mass, 1e-4, 10.0);
        } else if (k == "home") {
          if (r.numbers(f, what + ".home", 3, p)) home = f;
          if (home) b.x = p[0], b.y = p[1], b.yaw = p[2] * kDegree;
        } else if (f.IsMap()) {
          std::optional<YAML::Node> pressed;
          r.for_each(f, what + ".start", {"on", "pressed"}, [&](const std::string& sk, const YAML::Node&, const YAML::Node& o) {
            std::string text;
            if (sk == "on") {
              if (r.text(o, what + ".start.on", text)) on = StartOn{text, o, std::nullopt};
            } else if (!r.text(o, what + ".start.pressed", text) || (text != "true" && text != "false")) {
              r.error(o, what + ".start.pressed must be true or false");
            } else {
              b.start_pressed = text == "true";
              pressed = o;
            }
          });
          if (on) on->pressed = pressed;
          if (!on) r.error(f, what + ".start needs on: <brick or spot> (or give start: [x, y, yaw_deg])");
          has_start = on.has_value();
        } else if (r.numbers(f, what + ".start", 3, p)) {
          b.x = p[0];
          b.y = p[1];
          b.yaw = p[2] * kDegree;
          has_start = true;
        }
      });
      if (!has_start) {
        r.error(key, "brick '" + name + "' needs start: [x, y, yaw_deg] (on the table) or start: {on: <brick or spot>}");
        return;
      }
      if (!on && home) {
        r.error(*home, "brick '" + name + "' starts on the table: its start: is its table pose, home: is only for a "
                      "brick that starts on another brick or on a spot");
        return;
      }
      c.bricks.push_back(b);
      start_on.push_back(on);
      brick_keys.push_back(key);
      home_nodes.push_back(home);
    });
  }
  if (places_node) {
    r.for_each(places_node, "physics.places", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
      auto id = object_named(key, name);
      if (!id) return;
      PlaceConfig p;
      p.object = *id;
      p.name = name;
      bool has_kind = false, has_at = false;
      r.for_each(v, "physics.places." + name, {"kind", "at", "tolerance", "yaw_tolerance_deg"},
                 [&](const std::string& k, const YAML::Node&, const YAML::Node& f) {
        if (k == "tolerance") {
          r.number(f, "physics.places." + name + ".tolerance", p.tolerance, 1e-6, 0.1);
        } else if (k == "yaw_tolerance_deg") {
          if (r.number(f, "physics.places." + name + ".yaw_tolerance_deg", p.yaw_tolerance, 0.01, 45.0))
            p.yaw_tolerance *= kDegree;
        } else if (k == "kind") {
          std::string kind;
          if (!r.text(f, "physics.places." + name + ".kind", kind)) return;
          if (kind == "table") {
            p.kind = PlaceKind::Table;
            has_kind = true;
          } else if (kind == "spot") {
            p.kind = PlaceKind::Spot;
            has_kind = true;
          } else {
            r.error(f, "place kind must be table or spot, got '" + kind + "'");
          }
        } else {
          std::vector<double> at;
          if (r.numbers(f, "physics.places." + name + ".at", 3, at)) {
            p.x = at[0];
            p.y = at[1];
            p.yaw = at[2] * kDegree;
            has_at = true;
          }
        }
      });
      if (!has_kind) {
        r.error(key, "place '" + name + "' needs kind: table or kind: spot");
        return;
      }
      if (p.kind == PlaceKind::Spot && !has_at) {
        r.error(key, "spot '" + name + "' needs at: [x, y, yaw_deg]");
        return;
      }
      c.places.push_back(p);
    });
  }

  // Every object of the domain is a brick or a place: one error per missing object, naming it,
  // rather than one per predicate and action whose types hold it.
  for (std::size_t o = 0; o < domain.objects.size(); ++o) {
    if (declared.count(static_cast<model::ObjectId>(o))) continue;
    const model::Object& object = domain.objects[o];
    // Which map it belongs in: the one holding the objects of the smallest type it shares.
    bool near_brick = false, near_place = false;
    std::size_t smallest = domain.objects.size() + 1;
    for (const auto& type : domain.types) {
      if (type.objects.size() >= smallest ||
          std::find(type.objects.begin(), type.objects.end(), static_cast<model::ObjectId>(o)) == type.objects.end())
        continue;
      bool brick = false, place = false;
      for (model::ObjectId other : type.objects) {
        brick = brick || c.brick_index(other) >= 0;
        place = place || c.place_index(other) >= 0;
      }
      if (!brick && !place) continue;
      smallest = type.objects.size();
      near_brick = brick;
      near_place = place;
    }
    const bool as_place = near_place && !near_brick;
    const YAML::Node& where = as_place && places_node ? places_node : bricks_node ? bricks_node : section;
    std::string hint = as_place ? "add it to physics.places ({kind: spot, at: [x, y, yaw_deg]} or {kind: table})"
                       : near_brick ? "add it to physics.bricks ({start: [x, y, yaw_deg]})"
                                    : "add it to physics.bricks or physics.places";
    const model::SourceLoc& l = object.loc;
    r.error(where, "object '" + object.name + "' (declared at " + l.file + ":" + std::to_string(l.line) + ":" +
                       std::to_string(l.column) + ") is neither a brick nor a place of the physics scene: " + hint);
  }

  resolve_start_layout(r, c, start_on, brick_keys, home_nodes);

  // What kind of objects a type holds: all bricks, all places, or a mix.
  auto all_of = [&](model::TypeId type, bool bricks, bool places) {
    for (model::ObjectId o : domain.types[static_cast<std::size_t>(type)].objects) {
      // An undeclared object, or one whose entry had errors, was reported above, once, by name.
      if (c.brick_index(o) < 0 && c.place_index(o) < 0) continue;
      const bool is_brick = c.brick_index(o) >= 0, is_place = c.place_index(o) >= 0;
      if (!((bricks && is_brick) || (places && is_place))) return false;
    }
    return true;
  };

  if (!predicates_node) {
    r.error(section, "physics: needs a predicates: map binding each predicate to a geometric test");
  } else {
    r.for_each(predicates_node, "physics.predicates", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
      auto pid = domain.find_predicate(name);
      if (!pid) {
        r.error(key, "'" + name + "' is not a predicate of domain " + domain.name);
        return;
      }
      std::string test_name;
      if (!r.text(v, "physics.predicates." + name, test_name)) return;
      auto test = test_named(test_name);
      if (!test) {
        r.error(v, "unknown geometric test '" + test_name + "' (expected on, clear, holding, hand_empty or pressed)");
        return;
      }
      const auto& params = domain.predicates[static_cast<std::size_t>(*pid)].params;
      const std::size_t arity = *test == GeometricTest::On ? 2 : *test == GeometricTest::HandEmpty ? 0 : 1;
      if (params.size() != arity) {
        r.error(v, "test " + test_name + " takes " + std::to_string(arity) + " argument(s) but predicate " + name +
                       " has " + std::to_string(params.size()));
        return;
      }
      bool types_ok = true;
      switch (*test) {
        case GeometricTest::On:
          types_ok = all_of(params[0], true, false) && all_of(params[1], true, true);
          break;
        case GeometricTest::Clear:
          types_ok = all_of(params[0], true, true);
          break;
        case GeometricTest::Holding:
        case GeometricTest::Pressed:
          types_ok = all_of(params[0], true, false);
          break;
        case GeometricTest::HandEmpty:
          break;
      }
      if (!types_ok) {
        r.error(v, "test " + test_name + " needs bricks (and, for supports, declared places) in predicate " + name);
        return;
      }
      c.predicates.push_back({*pid, *test});
    });
    for (std::size_t p = 0; p < domain.predicates.size(); ++p)
      if (!c.predicate_binding(static_cast<model::PredicateId>(p)))
        r.error(predicates_node, "predicate " + domain.predicates[p].name + " has no geometric test");
  }

  if (!actions_node) {
    r.error(section, "physics: needs an actions: map binding each action to a skill");
  } else {
    r.for_each(actions_node, "physics.actions", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
      auto aid = domain.find_action(name);
      if (!aid) {
        r.error(key, "'" + name + "' is not an action of domain " + domain.name);
        return;
      }
      const auto& tmpl = domain.actions[static_cast<std::size_t>(*aid)];
      ActionBinding b;
      b.template_index = *aid;
      bool has_skill = false;
      YAML::Node support_key;
      auto param_named = [&](const YAML::Node& node, int& out) {
        std::string pname;
        if (!r.text(node, "parameter", pname)) return;
        for (std::size_t i = 0; i < tmpl.param_names.size(); ++i)
          if (tmpl.param_names[i] == pname) out = static_cast<int>(i);
        if (out < 0) r.error(node, "'" + pname + "' is not a parameter of action " + name);
      };
      r.for_each(v, "physics.actions." + name, {"skill", "brick", "onto"},
                 [&](const std::string& k, const YAML::Node& kn, const YAML::Node& f) {
                   if (k == "skill") {
                     std::string s;
                     if (!r.text(f, "skill", s)) return;
                     auto skill = skill_named(s);
                     if (!skill) {
                       r.error(f, "unknown skill '" + s + "' (expected pick, place or press)");
                       return;
                     }
                     b.skill = *skill;
                     has_skill = true;
                   } else if (k == "brick") {
                     param_named(f, b.brick_param);
                   } else {
                     support_key = kn;
                     param_named(f, b.support_param);
                   }
                 });
      if (!has_skill) {
        r.error(key, "action " + name + " needs skill: pick, place or press");
        return;
      }
      if (b.brick_param < 0) {
        r.error(key, "action " + name + " needs brick: <parameter>");
        return;
      }
      if (!all_of(tmpl.param_types[static_cast<std::size_t>(b.brick_param)], true, false)) {
        r.error(key, "the brick parameter of action " + name + " must be of a type made of declared bricks");
        return;
      }
      if (b.skill != SkillKind::Pick) {
        if (b.support_param < 0) {
          r.error(key, "action " + name + " needs onto: <parameter> for skill " + to_string(b.skill));
          return;
        }
        const bool places_ok = b.skill == SkillKind::Place;
        if (!all_of(tmpl.param_types[static_cast<std::size_t>(b.support_param)], true, places_ok)) {
          r.error(support_key, std::string("the onto parameter of action ") + name + " must be of a type made of " +
                                   (places_ok ? "declared bricks and places" : "declared bricks"));
          return;
        }
      } else if (b.support_param >= 0) {
        r.error(support_key, "skill pick takes no onto: parameter");
        return;
      }
      c.actions.push_back(b);
    });
    for (std::size_t a = 0; a < domain.actions.size(); ++a)
      if (!c.action_binding(static_cast<int>(a)))
        r.error(actions_node, "action " + domain.actions[a].name + " has no skill");
  }
  if (!model::has_errors(diags)) {
    check_init_against_layout(r, c);
    std::optional<YAML::Node> carry;
    if (const YAML::Node g = section["gripper"]; g && g.IsMap() && g["carry_height"]) carry = g["carry_height"];
    derive_carry_height(r, c, carry);
  }

  if (!model::has_errors(diags)) result.config = std::move(c);
  return result;
}

}  // namespace btforge::sim::physics
