#include "cli/tree_input.hpp"

#include <iostream>

#include "btforge/bt/tree_file.hpp"
#include "btforge/model/names.hpp"

namespace btforge::cli {
namespace {

// The ground leaf closest to a misspelt one, as a domain file's names get it (btforge/model/names.hpp).
std::string leaf_suggestion(const std::string& leaf, const bt::Vocabulary& vocabulary) {
  if (leaf.empty()) return {};
  std::vector<std::string> names;
  for (const auto* leaves : {&vocabulary.conditions(), &vocabulary.actions()})
    for (const bt::LeafInfo& info : *leaves) names.push_back(info.name);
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
