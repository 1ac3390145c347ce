// Example: load a domain, plan a reactive tree, print it and export it as BehaviorTree.CPP XML.
// Uses only the installed btforge package (examples/CMakeLists.txt).
//
//   plan_and_export DOMAIN.yaml [OUT.xml]
#include <fstream>
#include <iostream>

#include <btforge/bt/text_view.hpp>
#include <btforge/bt/xml.hpp>
#include <btforge/model/domain.hpp>
#include <btforge/model/grounding.hpp>
#include <btforge/planner/solve.hpp>

using namespace btforge;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: plan_and_export DOMAIN.yaml [OUT.xml]\n";
    return 2;
  }
  // 1. Load and validate: every problem is a diagnostic "file:line:col: error: ...".
  model::LoadResult loaded = model::load_domain_file(argv[1]);
  for (const model::Diagnostic& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return 2;
  const model::Domain& domain = *loaded.domain;

  // 2. Ground: every literal and action gets a dense id; the vocabulary names the tree's leaves.
  //    `grounded` shares ownership of the domain, so it may be kept or moved on its own.
  model::GroundResult ground = model::ground(domain);
  for (const model::Diagnostic& d : ground.diagnostics) std::cerr << d.str() << '\n';
  if (!ground.grounded) return 2;
  const model::Grounded& grounded = *ground.grounded;

  // 3. Plan the domain's goal from its init: PA-BT, then the complete search if PA-BT gives up.
  planner::Result result = planner::solve(planner::Problem::from_grounded(grounded));
  if (result.status != planner::Status::Solved) {
    std::cerr << argv[1] << ": no plan: " << result.reason << '\n';
    return 1;
  }
  std::cout << "planned by " << result.method << ": " << result.stats.nodes << " nodes, depth " << result.stats.depth
            << "\n\n"
            << bt::to_text_view(result.tree, grounded.vocabulary) << '\n';

  // 4. Export for BehaviorTree.CPP (v4 XML; register one node per leaf ID in your factory).
  const std::string xml = bt::to_btcpp_xml(result.tree, grounded.vocabulary);
  if (argc == 3) {
    std::ofstream out(argv[2]);
    out << xml;
    if (!out) {
      std::cerr << argv[2] << ": cannot write\n";
      return 2;
    }
    std::cout << "wrote " << argv[2] << '\n';
  } else {
    std::cout << xml;
  }
  return 0;
}
