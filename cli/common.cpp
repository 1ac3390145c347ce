#include "cli/common.hpp"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "bt/tree_file.hpp"
#include "model/pddl_reader.hpp"

namespace btforge::cli {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": error: cannot open file\n";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void add_domain_arguments(CLI::App& sub, std::string& domain, std::string& problem) {
  sub.add_option("domain", domain, "Domain file: YAML, or PDDL followed by its problem file")->required();
  sub.add_option("problem", problem, "PDDL problem file (with a PDDL domain file)");
}

namespace {

// Reads a YAML domain, or a PDDL domain with its problem; a mismatched pair is refused by name.
model::LoadResult read_domain_files(const std::string& path, const std::string& problem) {
  const bool pddl = model::is_pddl_file(path);
  if (!problem.empty() && !pddl) {
    model::LoadResult r;
    r.diagnostics.push_back({model::Severity::Error, model::SourceLoc{problem, 0, 0},
                             "a problem file goes with a PDDL domain, but " + path +
                                 " is a YAML domain, which has its own init and goal"});
    return r;
  }
  if (pddl && problem.empty()) {
    model::LoadResult r;
    r.diagnostics.push_back({model::Severity::Error, model::SourceLoc{path, 0, 0},
                             "a PDDL domain needs its problem file after it: DOMAIN.pddl PROBLEM.pddl"});
    return r;
  }
  return pddl ? model::load_pddl_files(path, problem) : model::load_domain_file(path);
}

}  // namespace

std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground,
                                          const std::string& problem) {
  model::LoadResult loaded = read_domain_files(path, problem);
  for (const auto& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return nullptr;
  auto out = std::make_unique<LoadedDomain>();
  out->domain = std::move(*loaded.domain);
  for (const auto& d : loaded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  model::GroundLimits limits;
  limits.max_ground_actions = max_ground;
  model::GroundResult grounded = model::ground(out->domain, limits);
  for (const auto& d : grounded.diagnostics) std::cerr << d.str() << '\n';
  if (!grounded.grounded) return nullptr;
  for (const auto& d : grounded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  out->grounded = std::move(*grounded.grounded);
  out->grounded.domain = &out->domain;
  return out;
}

std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text) {
  std::string text = genome_text;
  std::string source = "--genome";
  if (!tree_file.empty()) {
    auto content = read_file(tree_file);
    if (!content) return std::nullopt;
    text = std::move(*content);
    source = tree_file;
  }
  bt::TreeParse parsed = bt::load_tree_text(text, loaded.grounded.vocabulary);
  if (!parsed.ok()) {
    const bt::ParseError& e = *parsed.error;
    std::cerr << source;
    if (e.line > 0) std::cerr << ':' << e.line;
    if (e.line > 0 && e.column > 0) std::cerr << ':' << e.column;
    std::cerr << ": error: " << e.message << '\n';
    return std::nullopt;
  }
  return parsed.tree;
}

}  // namespace btforge::cli
