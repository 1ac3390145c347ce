// Binding checks of the Grounder (btforge/model/grounder/grounder.hpp): whether a partial binding meets
// an action's distinct-parameter rule and (in)equalities, and whether an object is of a type.
// Called while enumerating (for_each_binding.hpp) and matching (match.cpp).
#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

ObjectId Grounder::value(const Term& t, const std::vector<ObjectId>& args) {
  return t.is_param ? args[static_cast<std::size_t>(t.index)] : t.index;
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
  return g_.position_in_type[static_cast<std::size_t>(t)][static_cast<std::size_t>(o)] >= 0;
}

}  // namespace btforge::model::grounder
