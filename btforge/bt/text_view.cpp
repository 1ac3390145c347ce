#include "btforge/bt/text_view.hpp"

namespace btforge::bt {

std::string_view status_mark(Status s) {
  switch (s) {
    case Status::Success: return "[+]";
    case Status::Failure: return "[-]";
    case Status::Running: return "[~]";
    case Status::Idle: return "[ ]";
  }
  return "[ ]";
}

std::string to_text_view(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Status>& status) {
  std::string out;
  std::vector<std::int32_t> ends;  // subtree ends of the open ancestors
  const IdSpan<Status, std::int32_t> status_of(status);
  const auto n = static_cast<std::int32_t>(tree.size());
  for (std::int32_t i = 0; i < n; ++i) {
    while (!ends.empty() && ends.back() <= i) ends.pop_back();
    const Node& node = tree.node(i);
    if (!status.empty()) {
      out += status_mark(status_of.contains(i) ? status_of[i] : Status::Idle);
      out += ' ';
    }
    out.append(2 * ends.size(), ' ');
    switch (node.kind) {
      case NodeKind::Sequence: out += "Sequence"; break;
      case NodeKind::Fallback: out += "Fallback"; break;
      case NodeKind::SequenceMemory: out += "Sequence (memory)"; break;
      case NodeKind::FallbackMemory: out += "Fallback (memory)"; break;
      case NodeKind::Parallel: {
        const std::int32_t children = tree.child_count(i);
        out += node.threshold == 0
                   ? "Parallel (all " + std::to_string(children) + ")"
                   : "Parallel (" + std::to_string(node.threshold) + " of " + std::to_string(children) + ")";
        break;
      }
      case NodeKind::Condition: out += "condition " + vocabulary.name(node); break;
      case NodeKind::Action: out += "action " + vocabulary.name(node); break;
    }
    out += '\n';
    if (is_control(node.kind)) ends.push_back(i + node.size);
  }
  return out;
}

}  // namespace btforge::bt
