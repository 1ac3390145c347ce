// Every binding of every action (grounding without reachability, and reachable mode's fallback
// for an unreachable goal), and whether an action has any binding at all (tables.cpp's
// warning). Part of the Grounder (btforge/model/grounder/grounder.hpp); enumerate_all() is called by
// run() only.
#include "btforge/model/grounder/grounder.hpp"

#include "btforge/model/grounder/for_each_binding.hpp"

namespace btforge::model::grounder {

void Grounder::enumerate_all() {
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    std::vector<ObjectId> args(d_.actions[ai].param_types.size(), kUnbound);
    for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>& b) { emit(ai, b); });
  }
}

bool Grounder::has_binding(std::size_t ai) {
  // A member buffer, not a local: GCC 12 at -O2 reports a false -Wfree-nonheap-object on the
  // local vector's destructor once for_each_binding is inlined here.
  std::vector<ObjectId>& args = binding_probe_;
  args.assign(d_.actions[ai].param_types.size(), kUnbound);
  bool found = false;
  stop_enumeration_ = false;
  for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>&) {
    found = true;
    stop_enumeration_ = true;
  });
  stop_enumeration_ = false;
  return found;
}

}  // namespace btforge::model::grounder
