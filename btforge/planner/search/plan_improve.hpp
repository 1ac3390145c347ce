#pragma once
// Plan post-processing by window shortening: for each stretch a_{i+1}..a_j of a plan (at most
// `window` actions), a small bounded search from the state s_i looks for fewer actions that
// reach the regressed condition R_j (btforge/planner/search/plan_tree.hpp: what the rest of the plan needs),
// and splices them in. Because the rest of the plan runs from any state satisfying R_j, the
// result is again a plan; it also finds reorderings the state s_j itself would rule out (in
// gripper it turns "carry one ball, come back, carry the next" into one trip with both
// grippers). A local version of plan neighbourhood graph search (Nakhost and Müller 2010).
#include <cstdint>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

struct ShortenLimits {
  std::size_t window = 8;                 // actions replaced at most at once
  std::uint64_t states_per_window = 300;  // each window's search
  // All windows together: the searches' work (SearchResult::work), so that the result does not
  // depend on the machine's load; and CPU seconds of the thread, a safety net far above it.
  std::uint64_t max_work = 40'000'000;
  // With a larger budget at hand (solve's quality passes when PA-BT's plan looks poor), up to
  // this much per action of the plan: there is a window per action, and each costs the more the
  // larger the task (every state's FF). At 40 M gripper's windows reached the 70th action of 93
  // at 24 balls, the 14th of 237 at 60 (bench/RESULTS.md, "Closure cost and Gripper quality").
  std::uint64_t work_per_action = 1'000'000;
  double max_seconds = 2.0;
};
struct ShortenStats {
  std::uint64_t work = 0;
  bool time_limit = false;  // stopped by max_seconds
};

// `plan` must reach `goal` from `init`; the result does too and is never longer.
std::vector<model::ActionId> shorten_windows(const model::Grounded& g, const model::State& init,
                                             const std::vector<model::LiteralId>& goal,
                                             std::vector<model::ActionId> plan, const ShortenLimits& limits,
                                             const std::vector<char>& usable = {}, ShortenStats* stats = nullptr);

}  // namespace btforge::planner
