#include "bt/vocabulary.hpp"

#include <cctype>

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
