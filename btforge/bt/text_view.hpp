#pragma once
// An indented text view, one node per line, two spaces per level:
//   Sequence
//     Fallback
//       condition on(red,target)
//       action place(red,target)
// Control nodes read "Sequence", "Fallback", "Sequence (memory)", "Fallback (memory)",
// "Parallel (2 of 3)" or "Parallel (all 3)". With statuses (one per node, e.g.
// Executor::last_status()) every line starts with a mark: "[+]" success, "[-]" failure,
// "[~]" running, "[ ]" not reached.
#include <string>
#include <vector>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

std::string to_text_view(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Status>& status = {});

// "[+]", "[-]", "[~]", "[ ]".
std::string_view status_mark(Status s);

}  // namespace btforge::bt
