#include "btforge/bt/vocabulary.hpp"

#include <cctype>

#include "btforge/bt/tree_parse.hpp"

namespace btforge::bt {

std::string canonical_leaf_name(std::string_view name) {
  std::string out;
  out.reserve(name.size());
  for (char c : name)
    if (!std::isspace(static_cast<unsigned char>(c))) out.push_back(c);
  return out;
}

std::string negated_leaf_name(std::string_view positive) {
  std::string out(1, kNegationPrefix);
  out += positive;
  return out;
}

std::string unknown_leaf_message(std::string_view name, const Vocabulary& vocabulary) {
  const std::string canonical = canonical_leaf_name(name);
  if (canonical.size() > 1 && canonical[0] == kNegationPrefix) {
    const std::string positive = canonical.substr(1);
    if (const auto leaf = vocabulary.find(positive); leaf && leaf->kind == NodeKind::Condition) {
      // Negated conditions are grounded only for predicates that some precondition or goal
      // negates (planner/ and the worlds evaluate nothing else), so this one has none.
      const std::string head = positive.substr(0, positive.find('('));
      return "unknown leaf " + shown_token(name) + ": the domain never negates " + shown_token(head) +
             ", so it has no negated condition of it (the positive " + shown_token(positive) + " exists)";
    }
  }
  return "unknown leaf " + shown_token(name) + " (not a ground condition or action of the domain)";
}

void Vocabulary::reserve(std::size_t conditions, std::size_t actions) {
  conditions_.reserve(conditions);
  actions_.reserve(actions);
  by_name_.reserve(conditions + actions);
}

LeafId Vocabulary::add_condition(LeafInfo info) {
  const auto id = static_cast<LeafId>(conditions_.size());
  info.name = canonical_leaf_name(info.name);
  by_name_.emplace(info.name, Node::condition(id));
  conditions_.push_back(std::move(info));
  return id;
}

LeafId Vocabulary::add_action(LeafInfo info) {
  const auto id = static_cast<LeafId>(actions_.size());
  info.name = canonical_leaf_name(info.name);
  by_name_.emplace(info.name, Node::action(id));
  actions_.push_back(std::move(info));
  return id;
}

std::optional<Node> Vocabulary::find(std::string_view name) const {
  std::string key = canonical_leaf_name(name);
  auto it = by_name_.find(key);
  // A nullary literal is named without parentheses, but domains accept `hand_empty()` too, so a
  // tree written by hand may say it that way.
  if (it == by_name_.end() && key.size() > 2 && key.compare(key.size() - 2, 2, "()") == 0) {
    key.resize(key.size() - 2);
    it = by_name_.find(key);
  }
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

}  // namespace btforge::bt
