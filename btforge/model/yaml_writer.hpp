#pragma once
// The YAML spelling of a lifted task (what `btforge convert` writes): loading the text again
// gives a Domain that grounds to the same literals and actions, in the same order.
#include <string>

#include "btforge/model/domain.hpp"

namespace btforge::model {

// Why to_yaml cannot write `domain` (empty: it can): YAML has no conditional effects, hidden
// parameters, several actions of one name (a disjunctive precondition's) or a goal action yet;
// it cannot say an action cost from a function, nor tell an object from a type of the same name.
// The message starts with the FILE:LINE:COL of what it names when that has a place.
std::string yaml_unwritable(const Domain& domain);

// `header` becomes comment lines at the top.
std::string to_yaml(const Domain& domain, const std::string& header = "");

}  // namespace btforge::model
