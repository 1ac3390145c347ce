// The readers of the physics: section's scalar sub-sections (brick, table, contact, gripper,
// integrator, tolerances), one per sub-section; btforge/sim/scene_config.cpp reads the objects
// and bindings and calls these.
#include "btforge/sim/scene_sections.hpp"

#include <map>
#include <set>

namespace btforge::sim::physics {
namespace {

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

}  // namespace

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

// physics.brick: the default size and mass of every brick.
void read_brick_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  r.for_each(value, "physics.brick", {"size", "mass"},
             [&](const std::string& k, const YAML::Node&, const YAML::Node& v) {
               if (k == "mass") {
                 r.number(v, "physics.brick.mass", c.brick_mass, 1e-4, 10.0);
               } else {
                 read_size(r, v, "physics.brick.size", c.brick_size);
               }
             });
}

// physics.table: its height.
void read_table_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  read_numbers(r, value, "physics.table", {{"height", {&c.table_height, -10.0, 10.0}}});
}

// physics.contact: the box contact's stiffness, damping and friction.
void read_contact_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  auto& k = c.contact;
  read_numbers(r, value, "physics.contact",
               {{"stiffness", {&k.stiffness, 1.0, 1e9}},
                {"damping_ratio", {&k.damping_ratio, 0.0, 10.0}},
                {"friction", {&k.friction, 0.0, 5.0}},
                {"transition_velocity", {&k.transition_velocity, 1e-6, 1.0}},
                {"damping_depth", {&k.damping_depth, 1e-9, 1e-2}}});
}

// physics.gripper: the gripper's body, speeds, heights and grasp.
void read_gripper_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  auto& g = c.gripper;
  read_numbers(r, value, "physics.gripper",
               {{"mass", {&g.mass, 0.01, 100.0}},
                {"stiffness", {&g.stiffness, 1.0, 1e7}},
                {"speed", {&g.speed, 1e-3, 5.0}},
                {"min_motion_seconds", {&g.min_motion_seconds, 0.01, 100.0}},
                {"carry_height", {&g.carry_height, 0.0, 10.0}},
                {"approach_clearance", {&g.approach_clearance, 0.0, 1.0}},
                {"approach_distance", {&g.approach_distance, 0.0, 1.0}},
                {"approach_speed", {&g.approach_speed, 1e-3, 5.0}},
                {"approach_stop", {&g.approach_stop, 0.01, 10.0}},
                {"release_height", {&g.release_height, 0.0, 0.05}},
                {"grasp_stiffness", {&g.grasp_stiffness, 1.0, 1e9}},
                {"grasp_damping_ratio", {&g.grasp_damping_ratio, 0.0, 10.0}},
                {"press_force", {&g.press_force, 0.0, 1000.0}},
                {"press_hold", {&g.press_hold, 0.0, 10.0}},
                {"timeout", {&g.timeout, 0.1, 1000.0}}});
}

// physics.integrator: the method, accuracy, step caps and the crawl guard.
void read_integrator_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  auto& in = c.integrator;
  r.for_each(
      value, "physics.integrator",
      {"method", "accuracy", "fixed_step", "fast_step", "fast_speed", "sleep_speed", "max_steps_per_tick",
       "max_tick_realizations", "max_second_realizations", "max_cpu_seconds", "max_tick_cpu_seconds"},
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
        } else if (k == "max_tick_realizations") {
          r.whole_number(v, "physics.integrator.max_tick_realizations", in.max_tick_realizations, 100, 1000000000);
        } else if (k == "max_second_realizations") {
          r.whole_number(v, "physics.integrator.max_second_realizations", in.max_second_realizations, 100, 1000000000);
        } else if (k == "max_cpu_seconds" || k == "max_tick_cpu_seconds") {
          // The guard once measured CPU time, which made an episode's outcome depend on the
          // machine's speed; old scene files still load.
          r.warning(v, "physics.integrator." + k + " is no longer used: the crawl guard counts work (" +
                           (k == "max_cpu_seconds" ? "physics.integrator.max_second_realizations"
                                                   : "physics.integrator.max_tick_realizations") +
                           ", state realizations), so it decides the same on every machine");
        } else {
          r.whole_number(v, "physics.integrator.max_steps_per_tick", in.max_steps_per_tick, 10, 100000000);
        }
      });
}

// physics.tolerances: what the predicates accept as aligned, held and pressed.
void read_tolerances_section(SectionReader& r, const YAML::Node& value, SceneConfig& c) {
  auto& t = c.tolerances;
  read_numbers(r, value, "physics.tolerances",
               {{"xy", {&t.xy, 1e-6, 0.1}},
                {"z", {&t.z, 1e-6, 0.1}},
                {"yaw_deg", {&t.yaw, 0.01, 45.0, kDegree}},
                {"tilt_deg", {&t.tilt, 0.01, 45.0, kDegree}},
                {"reach", {&t.reach, 1e-6, 0.1}},
                {"grasp", {&t.grasp, 1e-5, 0.1}},
                {"press_capture", {&t.press_capture, 1e-5, 0.1}}});
}

}  // namespace btforge::sim::physics
