#pragma once
// The YAML spelling of a lifted task (what `btforge convert` writes): loading the text again
// gives a Domain that grounds to the same literals and actions, in the same order.
#include <string>

#include "btforge/model/domain.hpp"

namespace btforge::model {

// Why to_yaml cannot write `domain` (empty: it can). YAML has no disjunction (several actions
// of one name: a disjunctive precondition's variants), no rules (derived predicates, a goal that
// is no conjunction of literals), no action cost from a function, and cannot tell an object from
// a type of the same name. Conditional effects (`when:`) and hidden parameters (an `exists` in
// pre) it writes. The message starts with the FILE:LINE:COL of the construct it names.
std::string yaml_unwritable(const Domain& domain);

// `header` becomes comment lines at the top.
std::string to_yaml(const Domain& domain, const std::string& header = "");

}  // namespace btforge::model
