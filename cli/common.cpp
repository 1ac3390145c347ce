#include "cli/common.hpp"

#include <unistd.h>

#include <iostream>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/input_file.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::cli {

std::optional<std::string> read_file(const std::string& path) {
  std::string content;
  if (std::string e = io::read_input_file(path, content); !e.empty()) {
    std::cerr << path << ": error: " << e << '\n';
    return std::nullopt;
  }
  io::protect_input(path);
  return content;
}

bool output_path_ok(const std::string& path) {
  if (std::string e = io::output_problem(path); !e.empty()) {
    std::cerr << "btforge: error: " << e << '\n';
    return false;
  }
  return true;
}

std::string task_label(const model::Domain& domain) {
  return domain.problem_name.empty() ? domain.name : domain.name + "/" + domain.problem_name;
}

nlohmann::json task_json(const model::Domain& domain, const std::string& domain_file, const std::string& problem_file) {
  nlohmann::json j = {{"domain", domain.name}, {"domain_file", domain_file}};
  if (!problem_file.empty()) {
    j["problem"] = domain.problem_name;
    j["problem_file"] = problem_file;
  }
  return j;
}

bool run_directory_ok(const std::string& command, const std::string& dir) {
  if (dir != "-") return true;
  std::cerr << "btforge " << command << ": error: --out - would be a directory named '-': " << command
            << " writes a directory of files, not a stream; give a directory (--json prints the summary on "
               "stdout), or ./- for a directory of that name\n";
  return false;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void add_domain_arguments(CLI::App& sub, std::string& domain, std::string& problem) {
  sub.add_option("domain", domain, "Domain file: YAML, or PDDL followed by its problem file")->required();
  sub.add_option("problem", problem, "PDDL problem file (with a PDDL domain file)");
}

namespace {

// Reads a YAML domain, or a PDDL domain with its problem; a mismatched pair is refused by name.
// The domain file is read once (a pipe or a FIFO cannot be read again), then judged.
model::LoadResult read_domain_files(const std::string& path, const std::string& problem) {
  model::LoadResult r;
  const std::optional<std::string> text = model::read_source_file(path, "domain", r.diagnostics);
  if (!text) return r;
  const bool pddl = model::is_pddl_text(path, *text);
  if (!problem.empty() && !pddl) {
    r.diagnostics.push_back(
        {model::Severity::Error, model::SourceLoc{problem, 0, 0},
         "a problem file goes with a PDDL domain, but " + path + " is a YAML domain, which has its own init and goal"});
    return r;
  }
  if (pddl && problem.empty()) {
    r.diagnostics.push_back(
        {model::Severity::Error, model::SourceLoc{path, 0, 0}, model::pddl_file_alone_message(*text)});
    return r;
  }
  if (!pddl) return model::load_domain_text(*text, path);
  const std::optional<std::string> problem_text = model::read_source_file(problem, "problem", r.diagnostics);
  if (!problem_text) return r;
  return model::load_pddl_text(*text, path, *problem_text, problem);
}

}  // namespace

std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground, const std::string& problem,
                                          std::size_t max_variants) {
  io::protect_input(path);  // no -o, --trace or --out may write over the domain
  if (!problem.empty()) io::protect_input(problem);
  model::LoadResult loaded = read_domain_files(path, problem);
  for (const auto& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return nullptr;
  auto out = std::make_unique<LoadedDomain>();
  auto domain = std::make_shared<const model::Domain>(std::move(*loaded.domain));
  for (const auto& d : loaded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  model::GroundLimits limits;
  limits.max_ground_actions = max_ground;
  limits.max_effect_variants = max_variants;
  model::GroundResult grounded = model::ground(std::move(domain), limits);
  for (const auto& d : grounded.diagnostics) std::cerr << d.str() << '\n';
  if (!grounded.grounded) return nullptr;
  for (const auto& d : grounded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  out->grounded = std::move(*grounded.grounded);
  return out;
}

bool scene_reads(const model::Domain& domain) {
  if (!domain.physics.present()) return true;
  const sim::physics::SceneConfigResult scene = sim::physics::parse_scene_config(domain);
  if (scene.config) return true;
  for (const auto& d : scene.diagnostics) std::cerr << d.str() << '\n';
  return false;
}

}  // namespace btforge::cli
