#include "btforge/sim/scene_config.hpp"

#include "btforge/sim/number_text.hpp"
#include "btforge/sim/scene_sections.hpp"
#include "btforge/sim/section_reader.hpp"
#include "btforge/sim/start_layout.hpp"
#include "btforge/sim/world_agreement.hpp"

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

namespace {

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

// The objects the bricks: and places: maps declare, each once.
class Declared {
 public:
  Declared(SectionReader& r, const model::Domain& domain) : r_(r), domain_(domain) {}
  std::optional<model::ObjectId> object_named(const YAML::Node& key, const std::string& name) {
    auto id = domain_.find_object(name);
    if (!id) {
      r_.error(key, "'" + name + "' is not an object of domain " + domain_.name);
      return std::nullopt;
    }
    if (!ids_.insert(*id).second) {
      r_.error(key, "'" + name + "' is declared twice in the physics section");
      return std::nullopt;
    }
    return id;
  }
  const std::set<model::ObjectId>& ids() const { return ids_; }

 private:
  SectionReader& r_;
  const model::Domain& domain_;
  std::set<model::ObjectId> ids_;
};

// What the bricks: map leaves for resolve_start_layout, one entry per brick of c.bricks.
struct BrickStarts {
  std::vector<std::optional<StartOn>> on;
  std::vector<YAML::Node> keys;
  std::vector<std::optional<YAML::Node>> homes;
};

// A brick's start: {on: NAME, pressed: BOOL}; `on` when given and valid.
void read_start_map(SectionReader& r, const YAML::Node& f, const std::string& what, BrickConfig& b,
                    std::optional<StartOn>& on) {
  bool on_given = false;
  std::optional<YAML::Node> pressed;
  r.for_each(f, what + ".start", {"on", "pressed"}, [&](const std::string& sk, const YAML::Node&, const YAML::Node& o) {
    std::string text;
    if (sk == "on") {
      on_given = true;
      if (r.text(o, what + ".start.on", text)) on = StartOn{text, o, std::nullopt};
    } else if (!r.text(o, what + ".start.pressed", text) || (text != "true" && text != "false")) {
      r.error(o, what + ".start.pressed must be true or false");
    } else {
      b.start_pressed = text == "true";
      pressed = o;
    }
  });
  if (on) on->pressed = pressed;
  if (!on_given) r.error(f, what + ".start needs on: <brick or spot> (or give start: [x, y, yaw_deg])");
}

// The scene is a table top and its positions are metres: a pose farther than this from the
// gripper's home (above the origin) is more likely millimetres or centimetres written as metres
// than a scene. A warning, not an error: such a scene still runs, only slowly (the s11 trial's
// brick at x = 50 m timed out while the gripper travelled).
constexpr double kFarFromHome = 2.0;  // m

void warn_if_far(SectionReader& r, const YAML::Node& at, const std::string& what, double x, double y,
                 const SceneConfig& c) {
  const double d = std::hypot(x, y);
  if (!(d > kFarFromHome)) return;
  r.warning(at, what + " is " + fmt("%.3g", d) + " m from the gripper's home above (0, 0), more than " +
                    fmt("%.0f", kFarFromHome) + " m: positions are in metres (millimetres written as metres?); " +
                    "the gripper needs " + fmt("%.0f", d / c.gripper.speed) + " s to get there at " +
                    fmt("%.3g", c.gripper.speed) + " m/s");
}

// A table pose as every pose of the section is written, [x, y, yaw_deg] (metres, degrees), at
// `path`: into `into`'s x, y and yaw (radians) when it is three numbers, else the reader's error
// at the list and `into` unchanged. `label` names the pose in warn_if_far's warning.
template <class Posed>
bool read_pose(SectionReader& r, const YAML::Node& f, const std::string& path, const std::string& label,
               const SceneConfig& c, Posed& into) {
  std::vector<double> p;
  if (!r.numbers(f, path, 3, p)) return false;
  into.x = p[0];
  into.y = p[1];
  into.yaw = p[2] * kDegree;
  warn_if_far(r, f, label, p[0], p[1], c);
  return true;
}

// One entry of physics.bricks, added to c.bricks (and `starts`) when valid.
void read_brick(SectionReader& r, const std::string& name, const YAML::Node& key, const YAML::Node& v,
                model::ObjectId id, SceneConfig& c, BrickStarts& starts) {
  BrickConfig b;
  b.object = id;
  b.name = name;
  b.size = c.brick_size;
  b.mass = c.brick_mass;
  b.loc = r.loc(key);
  const std::string what = "physics.bricks." + name;
  bool has_start = false, start_given = false;  // valid / present (an invalid one is reported)
  std::optional<StartOn> on;
  std::optional<YAML::Node> home;
  r.for_each(v, what, {"start", "home", "size", "mass"},
             [&](const std::string& k, const YAML::Node&, const YAML::Node& f) {
               if (k == "size") {
                 read_size(r, f, what + ".size", b.size);
               } else if (k == "mass") {
                 r.number(f, what + ".mass", b.mass, 1e-4, 10.0);
               } else if (k == "home") {
                 if (read_pose(r, f, what + ".home", "the home of brick '" + name + "'", c, b)) home = f;
               } else if (f.IsMap()) {
                 start_given = true;
                 read_start_map(r, f, what, b, on);
                 has_start = on.has_value();
               } else {
                 start_given = true;
                 has_start = read_pose(r, f, what + ".start", "the start of brick '" + name + "'", c, b);
               }
             });
  if (!has_start) {
    if (!start_given)
      r.error(key, "brick '" + name + "' needs start: [x, y, yaw_deg] (on the table) or start: {on: <brick or spot>}");
    return;
  }
  if (!on && home) {
    r.error(*home, "brick '" + name +
                       "' starts on the table: its start: is its table pose, home: is only for a "
                       "brick that starts on another brick or on a spot");
    return;
  }
  c.bricks.push_back(b);
  starts.on.push_back(on);
  starts.keys.push_back(key);
  starts.homes.push_back(home);
}

void read_bricks_section(SectionReader& r, const YAML::Node& section, const YAML::Node& bricks, Declared& declared,
                         SceneConfig& c, BrickStarts& starts) {
  if (!bricks) {
    r.error(section, "physics: needs a bricks: map (name: {start: [x, y, yaw_deg]})");
    return;
  }
  r.for_each(bricks, "physics.bricks", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    if (auto id = declared.object_named(key, name)) read_brick(r, name, key, v, *id, c, starts);
  });
}

// One entry of physics.places, added to c.places when valid.
void read_place(SectionReader& r, const std::string& name, const YAML::Node& key, const YAML::Node& v,
                model::ObjectId id, SceneConfig& c) {
  PlaceConfig p;
  p.object = id;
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
                 has_at = read_pose(r, f, "physics.places." + name + ".at", "place '" + name + "'", c, p);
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
  for (std::size_t k = 0; k < c.places.size() && p.kind == PlaceKind::Spot; ++k)
    if (c.places[k].kind == PlaceKind::Spot) check_spots_apart(r, c, c.places[k], p, key);
  c.places.push_back(p);
}

void read_places_section(SectionReader& r, const YAML::Node& places, Declared& declared, SceneConfig& c) {
  if (!places) return;
  r.for_each(places, "physics.places", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    if (auto id = declared.object_named(key, name)) read_place(r, name, key, v, *id, c);
  });
}

// Every object of the domain is a brick or a place: one error per missing object, naming it,
// rather than one per predicate and action whose types hold it.
void report_undeclared_objects(SectionReader& r, const model::Domain& domain, const Declared& declared,
                               const SceneConfig& c, const YAML::Node& section, const YAML::Node& bricks,
                               const YAML::Node& places) {
  for (std::size_t o = 0; o < domain.objects.size(); ++o) {
    if (declared.ids().count(static_cast<model::ObjectId>(o))) continue;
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
    const YAML::Node& where = as_place && places ? places : bricks ? bricks : section;
    std::string hint = as_place     ? "add it to physics.places ({kind: spot, at: [x, y, yaw_deg]} or {kind: table})"
                       : near_brick ? "add it to physics.bricks ({start: [x, y, yaw_deg]})"
                                    : "add it to physics.bricks or physics.places";
    const model::SourceLoc& l = object.loc;
    r.error(where, "object '" + object.name + "' (declared at " + l.file + ":" + std::to_string(l.line) + ":" +
                       std::to_string(l.column) + ") is neither a brick nor a place of the physics scene: " + hint);
  }
}

// Whether every declared object of `type` is a brick (with `bricks`) or a place (with
// `places`). An undeclared object, or one whose entry had errors, was reported before, once,
// by name.
bool type_made_of(const model::Domain& domain, const SceneConfig& c, model::TypeId type, bool bricks, bool places) {
  for (model::ObjectId o : domain.type(type).objects) {
    if (c.brick_index(o) < 0 && c.place_index(o) < 0) continue;
    const bool is_brick = c.brick_index(o) >= 0, is_place = c.place_index(o) >= 0;
    if (!((bricks && is_brick) || (places && is_place))) return false;
  }
  return true;
}

// One entry of physics.predicates, added to c.predicates when valid.
void read_predicate(SectionReader& r, const model::Domain& domain, const std::string& name, const YAML::Node& key,
                    const YAML::Node& v, SceneConfig& c) {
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
  const auto& params = domain.predicate(*pid).params;
  const std::size_t arity = *test == GeometricTest::On ? 2 : *test == GeometricTest::HandEmpty ? 0 : 1;
  if (params.size() != arity) {
    r.error(v, "test " + test_name + " takes " + std::to_string(arity) + " argument(s) but predicate " + name +
                   " has " + std::to_string(params.size()));
    return;
  }
  const auto all_of = [&](model::TypeId type, bool bricks, bool places) {
    return type_made_of(domain, c, type, bricks, places);
  };
  bool types_ok = true;
  switch (*test) {
    case GeometricTest::On: types_ok = all_of(params[0], true, false) && all_of(params[1], true, true); break;
    case GeometricTest::Clear: types_ok = all_of(params[0], true, true); break;
    case GeometricTest::Holding:
    case GeometricTest::Pressed: types_ok = all_of(params[0], true, false); break;
    case GeometricTest::HandEmpty: break;
  }
  if (!types_ok) {
    r.error(v, "test " + test_name + " needs bricks (and, for supports, declared places) in predicate " + name);
    return;
  }
  c.predicates.push_back({*pid, *test});
}

void read_predicates_section(SectionReader& r, const model::Domain& domain, const YAML::Node& section,
                             const YAML::Node& predicates, SceneConfig& c) {
  if (!predicates) {
    r.error(section, "physics: needs a predicates: map binding each predicate to a geometric test");
    return;
  }
  // An entry that names the predicate but has an error is reported there once; "has no
  // geometric test" is only for a predicate the map does not name at all.
  std::vector<std::string> named;
  r.for_each(predicates, "physics.predicates", {},
             [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
               named.push_back(name);
               read_predicate(r, domain, name, key, v, c);
             });
  for (std::size_t p = 0; p < domain.predicates.size(); ++p)
    if (!c.predicate_binding(static_cast<model::PredicateId>(p)) &&
        std::find(named.begin(), named.end(), domain.predicates[p].name) == named.end())
      r.error(predicates, "predicate " + domain.predicates[p].name + " has no geometric test (add " +
                              domain.predicates[p].name + ": on, clear, holding, hand_empty or pressed to this map)");
}

// One entry of physics.actions, added to c.actions when valid.
void read_action(SectionReader& r, const model::Domain& domain, const std::string& name, const YAML::Node& key,
                 const YAML::Node& v, SceneConfig& c) {
  auto aid = domain.find_action(name);
  if (!aid) {
    r.error(key, "'" + name + "' is not an action of domain " + domain.name);
    return;
  }
  const auto& tmpl = domain.action(*aid);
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
  const std::size_t diagnostics_before = r.diagnostic_count();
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
  if (r.diagnostic_count() != diagnostics_before) return;  // what is missing follows from that error
  if (!has_skill) {
    r.error(key, "action " + name + " needs skill: pick, place or press");
    return;
  }
  if (b.brick_param < 0) {
    r.error(key, "action " + name + " needs brick: <parameter>");
    return;
  }
  if (!type_made_of(domain, c, tmpl.param_types[bt::to_index(b.brick_param)], true, false)) {
    r.error(key, "the brick parameter of action " + name + " must be of a type made of declared bricks");
    return;
  }
  if (b.skill != SkillKind::Pick) {
    if (b.support_param < 0) {
      r.error(key, "action " + name + " needs onto: <parameter> for skill " + to_string(b.skill));
      return;
    }
    const bool places_ok = b.skill == SkillKind::Place;
    if (!type_made_of(domain, c, tmpl.param_types[bt::to_index(b.support_param)], true, places_ok)) {
      r.error(support_key, std::string("the onto parameter of action ") + name + " must be of a type made of " +
                               (places_ok ? "declared bricks and places" : "declared bricks"));
      return;
    }
  } else if (b.support_param >= 0) {
    r.error(support_key, "skill pick takes no onto: parameter");
    return;
  }
  c.actions.push_back(b);
}

void read_actions_section(SectionReader& r, const model::Domain& domain, const YAML::Node& section,
                          const YAML::Node& actions, SceneConfig& c) {
  if (!actions) {
    r.error(section, "physics: needs an actions: map binding each action to a skill");
    return;
  }
  std::vector<std::string> named;  // as for predicates: an entry with an error is reported once
  r.for_each(actions, "physics.actions", {}, [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    named.push_back(name);
    read_action(r, domain, name, key, v, c);
  });
  for (std::size_t a = 0; a < domain.actions.size(); ++a)
    if (!c.action_binding(static_cast<int>(a)) &&
        std::find(named.begin(), named.end(), domain.actions[a].name) == named.end())
      r.error(actions, "action " + domain.actions[a].name + " has no skill (add " + domain.actions[a].name +
                           ": {skill: pick, place or press, brick: PARAM, onto: PARAM} to this map)");
}

}  // namespace

SceneConfigResult parse_scene_config(const model::Domain& domain) {
  SceneConfigResult result;
  auto& diags = result.diagnostics;
  SectionReader r(domain, diags);
  const YAML::Node& section = model::yaml_of(domain.physics);
  if (!section || section.IsNull()) {
    diags.push_back({model::Severity::Error,
                     {domain.file, 0, 0},
                     "the domain has no physics: section (needed by the physics world)"});
    return result;
  }
  SceneConfig c;
  // Undefined until the section names them: a map not written is missing, which the readers
  // below say at the section (a default node would read as a null map given without a location,
  // and every object would follow as "neither a brick nor a place").
  YAML::Node bricks_node(YAML::NodeType::Undefined), places_node(YAML::NodeType::Undefined),
      predicates_node(YAML::NodeType::Undefined), actions_node(YAML::NodeType::Undefined);

  r.for_each(
      section, "physics",
      {"brick", "table", "contact", "gripper", "integrator", "tolerances", "bricks", "places", "predicates", "actions"},
      [&](const std::string& key, const YAML::Node&, const YAML::Node& value) {
        if (key == "brick") {
          read_brick_section(r, value, c);
        } else if (key == "table") {
          read_table_section(r, value, c);
        } else if (key == "contact") {
          read_contact_section(r, value, c);
        } else if (key == "gripper") {
          read_gripper_section(r, value, c);
        } else if (key == "integrator") {
          read_integrator_section(r, value, c);
        } else if (key == "tolerances") {
          read_tolerances_section(r, value, c);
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

  // The maps of objects after the scalar sections (a brick's defaults come from brick:), then
  // the bindings, which check types against the declared objects.
  Declared declared(r, domain);
  BrickStarts starts;
  read_bricks_section(r, section, bricks_node, declared, c, starts);
  read_places_section(r, places_node, declared, c);
  if (bricks_node.IsDefined()) report_undeclared_objects(r, domain, declared, c, section, bricks_node, places_node);
  resolve_start_layout(r, c, declared.ids(), starts.on, starts.keys, starts.homes);
  read_predicates_section(r, domain, section, predicates_node, c);
  read_actions_section(r, domain, section, actions_node, c);
  if (!model::has_errors(diags)) {
    check_effects_against_physics(r, c, domain);
    check_init_against_layout(r, c);
    std::optional<YAML::Node> carry;
    if (const YAML::Node g = section["gripper"]; g && g.IsMap() && g["carry_height"]) carry = g["carry_height"];
    derive_carry_height(r, c, carry);
  }

  if (!model::has_errors(diags)) result.config = std::move(c);
  return result;
}

}  // namespace btforge::sim::physics
