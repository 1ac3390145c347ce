#pragma once
// Writes a tree in a named format to a file or stdout: the text formats of bt/tree_file.hpp, and
// png/svg pictures through Graphviz, and html (viewer/page.hpp: collapsible, searchable). Shared by
// `plan` and `show`.
#include <string>
#include <vector>

#include "bt/status.hpp"
#include "bt/tree.hpp"
#include "bt/vocabulary.hpp"

namespace btforge::cli {

// Every format name `--format` accepts.
const std::vector<std::string>& tree_output_formats();

// Whether this executable writes `format` (the lean btforge writes text, genome, json and dot
// only: cli/full_binary.hpp); every name of tree_output_formats() otherwise.
bool tree_output_available(const std::string& format);

// Writes `tree` as `format` to `output` (stdout when empty or "-"; png needs -o). An output path
// that must not be written (a directory, an input of the run: io::output_problem) is exit 2. `status` (one per
// node, or empty) marks the text view and colours the pictures. Returns an exit code and prints
// what went wrong. `max_depth` > 0 limits dot/png/svg to that many levels and collapses the
// html page below it; `title` names the html page.
int write_tree_output(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& format,
                      const std::string& output, const std::vector<bt::Status>& status = {}, int max_depth = 0,
                      const std::string& title = "");

}  // namespace btforge::cli
