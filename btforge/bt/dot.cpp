#include "btforge/bt/dot.hpp"

namespace btforge::bt {
namespace {

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

const char* status_colour(Status s) {
  switch (s) {
    case Status::Success: return "green";
    case Status::Failure: return "red";
    case Status::Running: return "blue";
    case Status::Idle: return nullptr;
  }
  return nullptr;
}

}  // namespace

std::string to_dot(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Status>& status, int max_depth,
                   bool left_to_right) {
  std::string out;
  out += "digraph behavior_tree {\n";
  out +=
      std::string("  graph [ordering=\"out\", fontname=\"Helvetica\"") + (left_to_right ? ", rankdir=LR" : "") + "];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=11, style=filled];\n";
  out += "  edge [arrowhead=none];\n";
  const auto n = static_cast<std::int32_t>(tree.size());
  // Level of every node (root 1), from the pre-order sizes.
  IdVector<int, std::int32_t> level(tree.size(), 1);
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t c = i + 1; c < i + tree.node(i).size; c += tree.node(c).size) level[c] = level[i] + 1;
  const IdSpan<Status, std::int32_t> status_of(status);
  const auto hidden = [&](std::int32_t i) { return max_depth > 0 && level[i] > max_depth; };
  for (std::int32_t i = 0; i < n; ++i) {
    if (hidden(i)) continue;
    const Node& node = tree.node(i);
    std::string label, shape, fill, extra;
    switch (node.kind) {
      case NodeKind::Sequence:
        label = "→";
        shape = "box";
        fill = "orange";
        break;
      case NodeKind::SequenceMemory:
        label = "→*";
        shape = "box";
        fill = "orange";
        extra = ", peripheries=2";
        break;
      case NodeKind::Fallback:
        label = "?";
        shape = "octagon";
        fill = "cyan";
        break;
      case NodeKind::FallbackMemory:
        label = "?*";
        shape = "octagon";
        fill = "cyan";
        extra = ", peripheries=2";
        break;
      case NodeKind::Parallel: {
        const std::int32_t children = tree.child_count(i);
        label = "⇉ " + std::to_string(node.threshold == 0 ? children : node.threshold) + "/" + std::to_string(children);
        shape = "parallelogram";
        fill = "gold";
        break;
      }
      case NodeKind::Condition:
        label = vocabulary.name(node);
        shape = "ellipse";
        fill = "lightgoldenrod1";
        break;
      case NodeKind::Action:
        label = vocabulary.name(node);
        shape = "box";
        fill = "gray90";
        extra = ", style=\"filled,rounded\"";
        break;
    }
    if (node.size > 1 && max_depth > 0 && level[i] == max_depth) {
      label += "\n(+" + std::to_string(node.size - 1) + " nodes)";
      extra += ", style=\"filled,dashed\"";
    }
    if (status_of.contains(i))
      if (const char* colour = status_colour(status_of[i])) extra += std::string(", color=") + colour + ", penwidth=3";
    out += "  n" + std::to_string(i) + " [label=" + quoted(label) + ", shape=" + shape + ", fillcolor=" + fill + extra +
           "];\n";
  }
  for (std::int32_t i = 0; i < n; ++i) {
    const Node& node = tree.node(i);
    const std::int32_t end = i + node.size;
    for (std::int32_t c = i + 1; c < end; c += tree.node(c).size)
      if (!hidden(c)) out += "  n" + std::to_string(i) + " -> n" + std::to_string(c) + ";\n";
  }
  out += "}\n";
  return out;
}

}  // namespace btforge::bt
