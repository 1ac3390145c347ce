#pragma once
// Reading the tree a command is given (run, show): apart from cli/common.hpp because it needs
// every tree format, BT.CPP XML (tinyxml2) included, and the lean btforge (cli/full_binary.hpp)
// links none of that.
#include <optional>
#include <string>

#include "btforge/bt/tree.hpp"
#include "cli/common.hpp"

namespace btforge::cli {

// Reads the tree from --tree FILE (genome text, BT.CPP XML or JSON) or --genome TEXT; prints
// FILE:LINE:COL errors. nullopt on error.
std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text);

}  // namespace btforge::cli
