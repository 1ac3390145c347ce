// btforge check DOMAIN: validate a domain; warnings for unused or unreachable parts. The
// physics: section, when there is one, is checked as `run --world physics` would: its own
// errors, the start layout against init, and the init literals on the built scene; the ga:
// section as evolve reads it.
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/json_errors.hpp"
#include "cli/planning.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/names.hpp"
#ifdef BTFORGE_HAS_PHYSICS
#include "btforge/sim/physics/physics_world.hpp"
#endif
#include "cli/flag_checks.hpp"
#include "btforge/io/text.hpp"

namespace btforge::cli {

namespace {

struct PhysicsCheck {
  bool present = false;
  bool valid = true;
#ifdef BTFORGE_HAS_PHYSICS
  std::optional<sim::physics::SceneConfig> config;
#else
  std::optional<int> config;  // a build without the physics world has no scene to check
#endif
  std::vector<model::Diagnostic> warnings;
};

// Prints the section's errors (located) on stderr.
PhysicsCheck check_physics(const LoadedDomain& loaded) {
  PhysicsCheck out;
  if (!loaded.domain().physics.present()) return out;
  out.present = true;
#ifdef BTFORGE_HAS_PHYSICS
  auto parsed = sim::physics::parse_scene_config(loaded.domain());
  for (const auto& d : parsed.diagnostics) {
    std::cerr << d.str() << '\n';
    if (d.severity == model::Severity::Warning) out.warnings.push_back(d);
  }
  if (!parsed.config) {
    out.valid = false;
    return out;
  }
  // The scene itself, built once: an init literal that does not hold in it geometrically.
  auto built = sim::physics::PhysicsWorld::create(loaded.grounded, *parsed.config);
  for (const auto& d : built.diagnostics) {
    std::cerr << d.str() << '\n';
    if (d.severity == model::Severity::Warning) out.warnings.push_back(d);
  }
  if (!built.world) {
    out.valid = false;
    return out;
  }
  out.config = std::move(parsed.config);
#endif
  return out;
}

#ifdef BTFORGE_HAS_PHYSICS
std::string metres(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v << " m";
  return s.str();
}
#endif

std::string template_literal(const model::Domain& d, const model::ActionTemplate& a, const model::LiteralTemplate& l) {
  std::string out = (l.negated ? "not " : "") + d.predicate(l.predicate).name;
  if (l.args.empty()) return out;
  for (std::size_t i = 0; i < l.args.size(); ++i) {
    const model::Term& t = l.args[i];
    out += (i ? "," : "(") + (t.is_param ? a.param_names[bt::to_index(t.index)] : d.object(t.index).name);
  }
  return out + ")";
}

bool same_literal(const model::LiteralTemplate& x, const model::LiteralTemplate& y) {
  if (x.predicate != y.predicate || x.negated != y.negated || x.args.size() != y.args.size()) return false;
  for (std::size_t i = 0; i < x.args.size(); ++i)
    if (x.args[i].is_param != y.args[i].is_param || x.args[i].index != y.args[i].index) return false;
  return true;
}

std::string at(const model::SourceLoc& l) {
  return l.line > 0 ? " (also at " + std::to_string(l.line) + ":" + std::to_string(l.column) + ")" : "";
}

// What is legal but almost surely a slip: an action that adds and deletes one literal (the add
// wins, so the delete does nothing) and a precondition written twice. Once per action name (ADL
// variants repeat their action's lists).
std::vector<model::Diagnostic> suspicious_actions(const model::Domain& d) {
  std::vector<model::Diagnostic> out;
  std::set<std::string> seen;
  for (const model::ActionTemplate& a : d.actions) {
    if (a.auxiliary || a.axiom || !seen.insert(a.name).second) continue;
    for (std::size_t i = 0; i < a.pre.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (same_literal(a.pre[i], a.pre[j])) {
          out.push_back({model::Severity::Warning, a.pre[i].loc,
                         "action '" + a.name + "' has the precondition " + template_literal(d, a, a.pre[i]) + " twice" +
                             at(a.pre[j].loc)});
          break;
        }
    for (const model::LiteralTemplate& del : a.del)
      for (const model::LiteralTemplate& add : a.add)
        if (same_literal(add, del)) {
          out.push_back({model::Severity::Warning, del.loc,
                         "action '" + a.name + "' adds and deletes " + template_literal(d, a, del) +
                             ": the add wins, so the delete does nothing" + at(add.loc)});
          break;
        }
  }
  return out;
}

// What the user wrote: actions by name (an ADL action compiles into variants, a goal beyond a
// conjunction into the rules of a derived goal atom, a derived predicate's rules into templates) and
// predicates but the compiled goal atom.
struct WrittenCounts {
  std::size_t actions = 0, predicates = 0;
};
WrittenCounts written_counts(const model::Domain& d) {
  std::set<std::string> names;
  std::set<model::PredicateId> goal_atoms;
  // An unsatisfiable goal compiles to its atom alone, which no action adds; it is declared in
  // the problem file, where no predicate of the user's is.
  for (model::PredicateId p = 0; p < static_cast<model::PredicateId>(d.predicates.size()); ++p)
    if (!d.problem_file.empty() && d.predicate(p).loc.file == d.problem_file) goal_atoms.insert(p);
  for (const model::ActionTemplate& a : d.actions) {
    if (a.auxiliary)
      for (const model::LiteralTemplate& l : a.add) goal_atoms.insert(l.predicate);
    else if (!a.axiom)
      names.insert(a.name);
  }
  return {names.size(), d.predicates.size() - goal_atoms.size()};
}

}  // namespace

CommandRun add_check_command(CLI::App& app) {
  struct Options {
    std::string domain, problem;
    bool json = false;
    std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
    std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("check", "Validate a domain file");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_flag("--json", opt->json, "Print a machine-readable summary on stdout");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  return [opt]() {
    auto loaded = load_domain(opt->domain, opt->max_ground, opt->problem, opt->max_variants);
    if (!loaded) return kExitInvalid;
    const model::Domain& d = loaded->domain();
    const model::Grounded& g = loaded->grounded;
    const PhysicsCheck physics = check_physics(*loaded);
    // The ga: section as evolve and compare read it, so a domain check says is valid runs there.
    const ga::ConfigParse ga_section = ga::read_ga_config(d);
    for (const auto& diagnostic : ga_section.diagnostics) std::cerr << diagnostic.str() << '\n';
    if (!physics.valid || !ga_section.ok()) return kExitInvalid;
    std::vector<model::Diagnostic> warnings = loaded->warnings;
    warnings.insert(warnings.end(), physics.warnings.begin(), physics.warnings.end());
    std::vector<model::Diagnostic> found = suspicious_actions(d);
    for (auto& w : unreachable_goal_literals(d, g)) found.push_back(std::move(w));
    for (auto& w : found) {
      std::cerr << w.str() << '\n';
      warnings.push_back(std::move(w));
    }
    const WrittenCounts written = written_counts(d);
    if (opt->json) {
      nlohmann::json out = {
          {"file", opt->domain},  // domain_file's older name
          {"types", model::declared_type_count(d)},
          {"objects", d.objects.size()},
          {"predicates", written.predicates},
          {"actions", written.actions},
          {"compiled_predicates", d.predicates.size()},
          {"compiled_action_templates", d.actions.size()},
          {"ground_literals", g.literal_count()},
          {"ground_actions", g.action_count()},
          {"warnings", nlohmann::json::array()},
          {"valid", true},
      };
      out.update(task_json(d, opt->domain, opt->problem));
      for (const auto& w : warnings) out["warnings"].push_back(diagnostic_json(w));
#ifdef BTFORGE_HAS_PHYSICS
      if (physics.config)
        out["physics"] = {{"bricks", physics.config->bricks.size()},
                          {"places", physics.config->places.size()},
                          {"carry_height", physics.config->gripper.carry_height}};
#endif
      std::cout << io::dump_json(out, 2) << '\n';
    } else {
      // The compiled counts only where they differ from what the file says.
      std::string compiled;
      if (written.predicates != d.predicates.size() || written.actions != d.actions.size())
        compiled = " (compiled: " + std::to_string(d.predicates.size()) + " predicates, " +
                   std::to_string(d.actions.size()) + " action templates)";
      std::cout << opt->domain << ": domain '" << d.name << "' is valid: " << model::declared_type_count(d)
                << " types, " << d.objects.size() << " objects, " << written.predicates << " predicates, "
                << written.actions << " actions" << compiled << "; " << g.literal_count() << " ground literals, "
                << g.action_count() << " ground actions; " << model::counted(warnings, model::Severity::Warning)
                << " warning(s)\n";
#ifdef BTFORGE_HAS_PHYSICS
      if (physics.config)
        std::cout << opt->domain << ": physics scene: " << physics.config->bricks.size() << " bricks, "
                  << physics.config->places.size() << " places, carry height "
                  << metres(physics.config->gripper.carry_height) << '\n';
#endif
    }
    return kExitOk;
  };
}

}  // namespace btforge::cli
