#pragma once
// The tower3 domain, loaded and grounded, with helpers to write trees as genome text.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "bt/genome.hpp"
#include "ga/evolve.hpp"
#include "ga/genes.hpp"
#include "model/domain.hpp"
#include "model/grounding.hpp"

namespace btforge::ga::testing {

struct Tower {
  model::Domain domain;
  model::Grounded grounded;

  explicit Tower(const std::string& relative_path = "domains/tower3.yaml") {
    auto loaded = model::load_domain_file(std::string(BTFORGE_SOURCE_DIR) + "/" + relative_path);
    for (const auto& d : loaded.diagnostics)
      if (d.severity == model::Severity::Error) ADD_FAILURE() << d.str();
    if (!loaded.domain) throw std::runtime_error(relative_path + " does not load");
    domain = std::move(*loaded.domain);
    auto g = model::ground(domain);
    if (!g.grounded) throw std::runtime_error(relative_path + " does not ground");
    grounded = std::move(*g.grounded);
    grounded.domain = &domain;
  }
  Tower(const Tower&) = delete;
  Tower& operator=(const Tower&) = delete;

  const bt::Vocabulary& vocabulary() const { return grounded.vocabulary; }
  bt::Tree tree(const std::string& genome) const {
    auto parsed = bt::parse_genome(genome, grounded.vocabulary);
    if (!parsed.ok()) throw std::runtime_error("bad genome '" + genome + "': " + parsed.errors.front().message);
    return parsed.tree;
  }
  std::string text(const bt::Tree& t) const { return bt::to_genome(t, grounded.vocabulary); }
  bt::Node leaf(const std::string& name) const {
    auto n = grounded.vocabulary.find(name);
    if (!n) throw std::runtime_error("no leaf " + name);
    return *n;
  }
  GeneSet genes(std::vector<std::string> controls = {"s", "f"}) const {
    return GeneSet::from_vocabulary(grounded.vocabulary, controls);
  }
  // The planner's tree for tower3 until the planner lands: tests/data/tower3.solution.genome.
  bt::Tree solution() const;
  Problem problem(double action_failure = 0.0) const {
    model::Domain d = domain;
    d.disturbances.action_failure_probability = action_failure;
    Problem p = symbolic_problem(grounded, d);
    p.planner_tree = solution();
    return p;
  }
};

std::string slurp(const std::string& path);

inline bt::Tree Tower::solution() const {
  return tree(slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
}

}  // namespace btforge::ga::testing
