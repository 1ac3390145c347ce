#pragma once
// A shipped domain, loaded and grounded, with name lookups: the fixture every test folder shares.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::testing {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A path in the source tree, from one relative to its root ("domains/tower3.yaml").
inline std::string source_path(const std::string& relative) { return std::string(BTFORGE_SOURCE_DIR) + "/" + relative; }

struct LoadedTestDomain {
  model::Domain domain;
  model::Grounded grounded;

  explicit LoadedTestDomain(const std::string& relative_path) {
    auto loaded = model::load_domain_file(source_path(relative_path));
    for (const auto& d : loaded.diagnostics)
      if (d.severity == model::Severity::Error) ADD_FAILURE() << d.str();
    if (!loaded.domain) throw std::runtime_error(relative_path + " does not load");
    domain = std::move(*loaded.domain);
    auto g = model::ground(domain);
    if (!g.grounded) throw std::runtime_error(relative_path + " does not ground");
    grounded = std::move(*g.grounded);
  }
  LoadedTestDomain(const LoadedTestDomain&) = delete;
  LoadedTestDomain& operator=(const LoadedTestDomain&) = delete;

  model::LiteralId literal(const std::string& name) const {
    auto node = grounded.vocabulary.find(name);
    if (!node || node->kind != bt::NodeKind::Condition) throw std::runtime_error("no literal " + name);
    return node->leaf;
  }
  model::ActionId action(const std::string& name) const {
    auto node = grounded.vocabulary.find(name);
    if (!node || node->kind != bt::NodeKind::Action) throw std::runtime_error("no action " + name);
    return node->leaf;
  }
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
};

}  // namespace btforge::testing
