#include "cli/tree_input.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <utility>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/model/names.hpp"

namespace btforge::cli {
namespace {

bool same_ignoring_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// "; place takes no 'table' as argument 2 (s)" for each argument no ground leaf of HEAD takes
// there, when the vocabulary has leaves of HEAD with as many arguments; "" otherwise. SAME_ARGS:
// a leaf of another head with exactly these arguments (the leaf meant, often), or "".
std::string argument_hint(const std::string& head, const std::vector<std::string>& args,
                          const bt::Vocabulary& vocabulary, std::string& same_args) {
  bool head_known = false;
  std::vector<bool> taken(args.size(), false);
  const std::vector<std::string>* ports = nullptr;
  for (const auto* leaves : {&vocabulary.conditions(), &vocabulary.actions()}) {
    bool in_this_kind = false;
    for (const bt::LeafInfo& info : *leaves) {
      if (info.head != head || info.args.size() != args.size()) continue;
      head_known = in_this_kind = true;
      ports = &info.port_names;
      for (std::size_t k = 0; k < args.size(); ++k) taken[k] = taken[k] || info.args[k] == args[k];
    }
    // The leaf meant is of the same kind: an action for an action template.
    // Of those, a template whose name holds HEAD first (place -> place_on_table, not pick), then
    // the one spelt most like it.
    std::pair<bool, std::size_t> best{true, std::string::npos};
    if (in_this_kind && !args.empty())
      for (const bt::LeafInfo& info : *leaves) {
        if (info.head == head || info.args != args) continue;
        const std::pair<bool, std::size_t> score{info.head.find(head) == std::string::npos,
                                                 model::edit_distance(head, info.head)};
        if (score < best) {
          best = score;
          same_args = info.name;
        }
      }
  }
  std::string out;
  if (!head_known) return out;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (taken[k]) continue;
    out += "; " + bt::shown_token(head, false) + " takes no " + bt::shown_token(args[k]) + " as argument " +
           std::to_string(k + 1);
    if (ports && ports->size() == args.size()) out += " (" + (*ports)[k] + ")";
  }
  return out;
}

// The ground leaf meant by a misspelt one: the same name in another case, else (when the leaf's
// template exists) which argument it does not take and a leaf with the same arguments, else the
// closest name, as a domain file's names get it (btforge/model/names.hpp).
std::string leaf_suggestion(const std::string& leaf, const bt::Vocabulary& vocabulary) {
  if (leaf.empty()) return {};
  const std::string canonical = bt::canonical_leaf_name(leaf);
  std::vector<std::string> names;
  for (const auto* leaves : {&vocabulary.conditions(), &vocabulary.actions()})
    for (const bt::LeafInfo& info : *leaves) {
      if (same_ignoring_case(info.name, canonical)) return model::suggestion(info.name);
      names.push_back(info.name);
    }
  const std::size_t open = canonical.find('(');
  if (open != std::string::npos && open > 0 && canonical.back() == ')') {
    std::vector<std::string> args;
    const std::string inside = canonical.substr(open + 1, canonical.size() - open - 2);
    for (std::size_t from = 0; !inside.empty();) {
      const std::size_t comma = inside.find(',', from);
      args.push_back(inside.substr(from, comma - from));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    std::string same_args;
    const std::string hint = argument_hint(canonical.substr(0, open), args, vocabulary, same_args);
    if (!hint.empty())
      return hint + model::suggestion(same_args.empty() ? model::closest_name(leaf, names) : same_args);
  }
  return model::suggestion(model::closest_name(leaf, names));
}

}  // namespace

std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text) {
  std::string text = genome_text;
  std::string source = "--genome";
  if (!tree_file.empty()) {
    auto content = read_file(tree_file);
    if (!content) return std::nullopt;
    text = std::move(*content);
    source = tree_file;
  }
  bt::TreeParse parsed = bt::load_tree_text(text, loaded.grounded.vocabulary);
  if (!parsed.ok()) {
    const bt::ParseError& e = *parsed.error;
    std::cerr << source;
    if (e.line > 0) std::cerr << ':' << e.line;
    if (e.line > 0 && e.column > 0) std::cerr << ':' << e.column;
    std::cerr << ": error: " << e.message << leaf_suggestion(e.unknown_leaf, loaded.grounded.vocabulary) << '\n';
    return std::nullopt;
  }
  return parsed.tree;
}

}  // namespace btforge::cli
