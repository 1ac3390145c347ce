// Bindings of the Grounder (btforge/model/grounder/grounder.hpp): whether a partial binding meets an
// action's distinct-parameter rule and (in)equalities, whether an object is of a type, every
// binding of every action (grounding without reachability, and reachable mode's fallback for
// an unreachable goal) and whether an action has any binding at all (tables.cpp's warning).
// The walk itself, a template, is for_each_binding.hpp. enumerate_all() is called by run().
#include "btforge/model/grounder/grounder.hpp"

#include "btforge/model/grounder/for_each_binding.hpp"

namespace btforge::model::grounder {

// ----- binding checks ----------------------------------------------------------------------------

ObjectId Grounder::value(const Term& t, const std::vector<ObjectId>& args) {
  return t.is_param ? args[bt::to_index(t.index)] : t.index;
}

// Whether the bound part of `args` meets the action's constraints (distinct parameters and
// (in)equalities); unbound parameters are not judged yet.
bool Grounder::consistent(std::size_t ai, const std::vector<ObjectId>& args) const {
  const ActionTemplate& a = d_.actions[ai];
  // Hidden parameters (an exists) may bind any object, also one a shown parameter binds.
  if (a.distinct_params)
    for (std::size_t i = 0, n = a.shown_count(); i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (args[i] >= 0 && args[i] == args[j]) return false;
  for (const TermConstraint& c : a.constraints) {
    const ObjectId l = value(c.left, args), r = value(c.right, args);
    if (l < 0 || r < 0) continue;
    if ((l == r) != c.equal) return false;
  }
  return true;
}

bool Grounder::of_type(ObjectId o, TypeId t) const {
  return g_.position_in_type[bt::to_index(t)][bt::to_index(o)] >= 0;
}

// ----- every binding -----------------------------------------------------------------------------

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
