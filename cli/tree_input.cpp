#include "cli/tree_input.hpp"

#include <iostream>

#include "bt/tree_file.hpp"

namespace btforge::cli {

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
    std::cerr << ": error: " << e.message << '\n';
    return std::nullopt;
  }
  return parsed.tree;
}

}  // namespace btforge::cli
