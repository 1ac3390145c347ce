// One greedy search on a PDDL task with options from the command line, for studying the
// complete search's stages (not built by default targets' tests).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/search/search.hpp"

using namespace btforge;

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  planner::GreedyOptions o;
  planner::SearchLimits l;
  l.cpu_time = true;
  l.max_seconds = 30;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    auto v = [&] { return std::string(argv[++i]); };
    if (a == "--nolm")
      o.landmarks = false;
    else if (a == "--nopref")
      o.preferred = false;
    else if (a == "--nolmpref")
      o.landmark_preferred = false;
    else if (a == "--idorder")
      o.id_order = true;
    else if (a == "--notype")
      o.type_based = false;
    else if (a == "--nonovel")
      o.novelty = false;
    else if (a == "--boost")
      o.boost = std::atoi(v().c_str());
    else if (a == "--work")
      l.max_work = std::strtoull(v().c_str(), nullptr, 10);
    else if (a == "--states")
      l.max_states = std::strtoull(v().c_str(), nullptr, 10);
    else if (a == "--seconds")
      l.max_seconds = std::atof(v().c_str());
    else if (a == "--seed")
      o.seed = std::strtoull(v().c_str(), nullptr, 10);
    else if (a == "--stall")
      o.stall_work = std::strtoull(v().c_str(), nullptr, 10);
    else {
      std::fprintf(stderr, "unknown %s\n", a.c_str());
      return 2;
    }
  }
  const model::LoadResult lr = model::load_pddl_files(argv[1], argv[2]);
  if (!lr.domain) return 1;
  model::GroundResult gr = model::ground(*lr.domain);
  if (!gr.grounded) return 1;
  const planner::Problem p = planner::Problem::from_grounded(*gr.grounded);
  const planner::Analysis an(p);
  std::vector<char> usable(gr.grounded->action_count(), 0);
  for (std::size_t i = 0; i < usable.size(); ++i) usable[i] = an.usable(static_cast<model::ActionId>(i)) ? 1 : 0;
  const double t0 = planner::thread_cpu_seconds();
  const planner::SearchResult r = planner::greedy_search(p, l, o, usable);
  std::printf("outcome=%d plan=%zu expanded=%llu evaluated=%llu stored=%llu work=%llu best_h=%d h0=%d cpu=%.2f %s\n",
              static_cast<int>(r.outcome), r.plan.size(), (unsigned long long)r.expanded,
              (unsigned long long)r.evaluated, (unsigned long long)r.stored, (unsigned long long)r.work, r.best_h,
              r.initial_h, planner::thread_cpu_seconds() - t0, r.reason.c_str());
}
