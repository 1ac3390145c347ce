#pragma once
// Graphviz DOT, drawn as py_trees draws trees: Sequence an orange box '→', Fallback a cyan
// octagon '?', Parallel a gold parallelogram '⇉' (with its threshold); memory variants carry a
// '*' and a double border; conditions are ellipses, actions boxes. `ordering="out"` keeps
// children left to right in tree order.
#include <string>
#include <vector>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

// `status` (one entry per node, e.g. Executor::last_status()) outlines each node in its status
// colour: success green, failure red, running blue, idle unchanged. Empty: no status colours.
// `max_depth` > 0 draws the first max_depth levels only (the root is level 1): a control node on
// the last level whose children are hidden is dashed and says how many nodes it hides.
// `left_to_right` lays levels out as columns (rankdir LR), for trees far wider than deep.
std::string to_dot(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Status>& status = {},
                   int max_depth = 0, bool left_to_right = false);

}  // namespace btforge::bt
