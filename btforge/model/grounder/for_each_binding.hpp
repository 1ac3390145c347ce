#pragma once
// Private to the grounder (btforge/model/grounder/grounder.hpp): Grounder::for_each_binding, a template
// over what is done with each binding, so it is defined here for the files that walk
// bindings: bindings.cpp (every binding) and explore.cpp (actions without preconditions, and
// the parameters left open once every precondition is matched).
#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

// Depth-first over parameters in order, last parameter fastest; a constraint broken by a
// prefix prunes every binding below it.
template <class Visit>
void Grounder::for_each_binding(std::size_t ai, std::vector<ObjectId>& args, std::size_t depth, Visit&& visit) {
  const ActionTemplate& a = d_.actions[ai];
  if (failed_) return;
  // Before any parameter is bound: an (in)equality of two objects, and one over parameters a
  // caller bound already, rule the action out here or nowhere (an action without parameters
  // never reaches the check below).
  if (depth == 0 && !consistent(ai, args)) return;
  if (depth == a.param_types.size()) {
    visit(args);
    return;
  }
  if (args[depth] != kUnbound) {
    for_each_binding(ai, args, depth + 1, visit);
    return;
  }
  for (ObjectId o : d_.type(a.param_types[depth]).objects) {
    args[depth] = o;
    if (consistent(ai, args)) for_each_binding(ai, args, depth + 1, visit);
    if (failed_ || stop_enumeration_) break;
  }
  args[depth] = kUnbound;
}

}  // namespace btforge::model::grounder
