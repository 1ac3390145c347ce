// The Grounder's top level (btforge/model/grounder/grounder.hpp): run() checks the Domain, lays out the
// literals, compiles the actions and grounds them (the reachable ones, or every binding), then
// builds the tables; fail() and type_size() are shared by every part. Called by ground()
// (btforge/model/grounder/ground.cpp) only.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <limits>

namespace btforge::model::grounder {

bool Grounder::run() {
  if (const std::string why = inconsistency(d_); !why.empty())
    return fail(SourceLoc{d_.file, 0, 0}, "inconsistent domain: " + why);
  id_cap_ = std::min<std::uint64_t>(limits_.max_ground_actions,
                                    static_cast<std::uint64_t>(std::numeric_limits<LiteralId>::max()));
  for (const auto& v : d_.function_values) {
    std::vector<int> key{v.function};
    key.insert(key.end(), v.args.begin(), v.args.end());
    function_values_.emplace(std::move(key), v.value);
  }
  find_static_and_negated();
  if (!limits_.reachable_only && !check_full_action_count()) return false;
  if (!build_layout()) return false;
  compile_actions();
  reachable_ = limits_.reachable_only;
  if (reachable_) {
    explore();
    // A goal the relaxation never reaches makes the task unsolvable; a small task is then
    // grounded in full (but the bindings static facts rule out, emit()), so the planner can say
    // which precondition no action provides (btforge/planner/analysis/reachability.cpp explains
    // through the unreachable actions).
    if (!failed_ && !goal_reached() && full_action_count() <= kFullFallbackActions) {
      reachable_ = false;
      fallback_ = true;
      record_left_out_ = cost_left_out_.empty();
      g_.actions.clear();
      enumerate_all();
    }
  } else {
    enumerate_all();
  }
  if (failed_) return false;
  materialize();
  split_axioms(d_, g_);
  finish();
  return true;
}

bool Grounder::fail(SourceLoc loc, std::string msg) {
  result_.diagnostics.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
  failed_ = true;
  return false;
}

std::uint64_t Grounder::type_size(TypeId t) const { return static_cast<std::uint64_t>(d_.type(t).objects.size()); }

}  // namespace btforge::model::grounder
