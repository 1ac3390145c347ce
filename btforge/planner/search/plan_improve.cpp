#include "btforge/planner/search/plan_improve.hpp"

#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/search/search.hpp"

namespace btforge::planner {

std::vector<model::ActionId> shorten_windows(const model::Grounded& g, const model::State& init,
                                             const std::vector<model::LiteralId>& goal,
                                             std::vector<model::ActionId> plan, const ShortenLimits& limits,
                                             const std::vector<char>& usable, ShortenStats* stats) {
  const double start = thread_cpu_seconds();
  ShortenStats local;
  ShortenStats& st = stats != nullptr ? *stats : local;
  Problem sub;
  sub.grounded = &g;
  std::vector<model::State> states;
  std::vector<std::vector<model::LiteralId>> regressed;
  bool changed = true;
  std::size_t i = 0;
  while (i + 1 < plan.size()) {
    if (changed) {
      // States along the plan and the regressed conditions, again after every splice.
      states.assign(1, init);
      for (model::ActionId a : plan) {
        states.push_back(states.back());
        model::apply(g, a, states.back());
      }
      regressed = regress_plan(g, goal, plan);
      changed = false;
    }
    if (st.work >= limits.max_work) break;
    const double left = limits.max_seconds - (thread_cpu_seconds() - start);
    if (left <= 0.0) {
      st.time_limit = true;
      break;
    }
    const std::size_t j = std::min(plan.size(), i + limits.window);
    sub.init = states[i];
    sub.goal = regressed[j];
    SearchLimits sl;
    sl.max_states = limits.states_per_window;
    sl.max_work = limits.max_work - st.work;
    sl.max_seconds = left;
    sl.cpu_time = true;
    const SearchResult r = weighted_astar_search(sub, sl, 2, usable, j - i);
    st.work += r.work;
    if (r.time_limit) {
      st.time_limit = true;
      break;
    }
    if (r.outcome == SearchOutcome::Found && r.plan.size() < j - i) {
      std::vector<model::ActionId> next(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(i));
      next.insert(next.end(), r.plan.begin(), r.plan.end());
      next.insert(next.end(), plan.begin() + static_cast<std::ptrdiff_t>(j), plan.end());
      plan.swap(next);
      changed = true;
      continue;  // the same start may shorten again
    }
    ++i;
  }
  return plan;
}

}  // namespace btforge::planner
