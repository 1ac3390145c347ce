#pragma once
// Writes a tree in a named format to a file or stdout: the text formats of btforge/bt/tree_file.hpp, and
// png/svg pictures through Graphviz, and html (btforge/viewer/page.hpp: collapsible, searchable). Shared by
// `plan` and `show`.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::cli {

// Every format name `--format` accepts.
const std::vector<std::string>& tree_output_formats();

// Whether this executable writes `format` (the lean btforge writes text, genome, json and dot
// only: cli/full_binary.hpp); every name of tree_output_formats() otherwise.
bool tree_output_available(const std::string& format);

// How a picture (png, svg) is drawn when no --depth is given: every level top down when that is
// at most about kPictureWidthPixels wide; else the first `depth` levels (deeper subtrees
// collapsed into their roots with "+N nodes"), top down or left to right (levels as columns,
// for trees far wider than deep), whichever shows more levels within that width and height.
inline constexpr double kPictureWidthPixels = 4000;
struct PictureLayout {
  int depth = 0;  // 0: every level
  bool left_to_right = false;
};
PictureLayout picture_layout(const bt::Tree& tree, const bt::Vocabulary& vocabulary);

// --depth N of plan and show.
void add_depth_option(CLI::App& sub, int& depth);

// Writes `tree` as `format` to `output` (stdout when empty or "-"; png needs -o). An output path
// that must not be written (a directory, an input of the run: io::output_problem) is exit 2. `status` (one per
// node, or empty) marks the text view and colours the pictures. Returns an exit code and prints
// what went wrong. `max_depth` > 0 limits dot/png/svg to that many levels and collapses the
// html page below it (0: png and svg as picture_layout says, and a note on stderr when levels are hidden); `title`
// names the html page.
int write_tree_output(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& format,
                      const std::string& output, const std::vector<bt::Status>& status = {}, int max_depth = 0,
                      const std::string& title = "");

}  // namespace btforge::cli
