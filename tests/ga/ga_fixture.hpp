#pragma once
// The tower3 domain, loaded and grounded, with helpers to write trees as genome text.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "btforge/bt/genome.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/genes.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "tests/common/domain_fixture.hpp"

namespace btforge::ga::testing {

struct Tower : btforge::testing::LoadedTestDomain {
  explicit Tower(const std::string& relative_path = "domains/tower3.yaml") : LoadedTestDomain(relative_path) {}

  const bt::Vocabulary& vocabulary() const { return grounded.vocabulary; }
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

using btforge::testing::slurp;

inline bt::Tree Tower::solution() const {
  return tree(slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
}

// The tower3 fixture, loaded once per test program and shared by the tests that use it.
inline Tower& tower() {
  static Tower t;
  return t;
}

// An emptied temporary directory path for one test, unique to this process (not created).
inline std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("btforge_ga_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

// A run of `c` on `p` that checkpoints and writes its outputs in `dir`.
inline EvolveResult evolve_in(const std::string& dir, const Problem& p, const GaConfig& c) {
  RunOptions o;
  o.out_dir = dir;
  return evolve(p, c, o);
}

}  // namespace btforge::ga::testing
