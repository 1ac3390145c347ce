#include "cli/tree_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "btforge/bt/dot.hpp"
#include "btforge/bt/text_view.hpp"
#include "btforge/bt/tree_file.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#ifndef BTFORGE_LEAN
#include "cli/external_tools.hpp"
#endif
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/input_file.hpp"
#ifndef BTFORGE_LEAN
#include "btforge/viewer/page.hpp"
#endif

namespace btforge::cli {

const std::vector<std::string>& tree_output_formats() {
  static const std::vector<std::string> formats = {"text", "genome", "json", "dot", "xml", "png", "svg", "html"};
  return formats;
}

PictureLayout picture_layout(const bt::Tree& tree, const bt::Vocabulary& vocabulary) {
  const auto n = static_cast<std::int32_t>(tree.size());
  bt::IdVector<int, std::int32_t> level(tree.size(), 1);
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t c = i + 1; c < i + tree.node(i).size; c += tree.node(c).size) level[c] = level[i] + 1;
  const int depth = tree.empty() ? 0 : *std::max_element(level.begin(), level.end());
  // Graphviz's sizes of a node drawn on the last level shown (`collapsed`: it says "(+N nodes)"),
  // in pixels of a 96 dpi png, fitted to the shipped domains' trees: a node is about 4 px a
  // letter plus 110 wide (an octagon 50 more) with the gap to its neighbour, and 72 high (a
  // collapsed one two lines, 90) with its gap.
  const auto width = [&](std::int32_t i, bool collapsed) {
    const bt::Node& node = tree.node(i);
    std::size_t letters = bt::is_leaf(node.kind) ? vocabulary.name(node).size() : 3;
    if (collapsed) letters = std::max(letters, std::to_string(node.size - 1).size() + 9);
    const bool octagon = node.kind == bt::NodeKind::Fallback || node.kind == bt::NodeKind::FallbackMemory;
    return 4.0 * static_cast<double>(letters) + 110.0 + (octagon ? 50.0 : 0.0);
  };
  // Top down, a picture is as wide as its widest level; left to right, as wide as its levels'
  // widest nodes side by side and as high as its fullest level.
  const auto fits = [&](int shown, bool left_to_right) {
    std::vector<double> across(static_cast<std::size_t>(shown) + 1, 0.0), widest = across, high = across;
    for (std::int32_t i = 0; i < n; ++i) {
      const auto l = bt::to_index(level[i]);
      if (l > static_cast<std::size_t>(shown)) continue;
      const bool collapsed = static_cast<int>(l) == shown && tree.node(i).size > 1;
      across[l] += width(i, collapsed);
      widest[l] = std::max(widest[l], width(i, collapsed));
      high[l] += collapsed ? 90.0 : 72.0;
    }
    if (!left_to_right) return *std::max_element(across.begin(), across.end()) <= kPictureWidthPixels;
    double total = 0.0;
    for (double w : widest) total += w;
    return total <= kPictureWidthPixels && *std::max_element(high.begin(), high.end()) <= kPictureWidthPixels;
  };
  const auto deepest = [&](bool left_to_right) {
    int shown = 1;
    while (shown < depth && fits(shown + 1, left_to_right)) ++shown;
    return shown;
  };
  const int top_down = deepest(false);
  if (top_down >= depth) return {};
  const int left_to_right = deepest(true);
  if (left_to_right > top_down) return {left_to_right >= depth ? 0 : left_to_right, true};
  return {top_down, false};
}

void add_depth_option(CLI::App& sub, int& depth) {
  sub.add_option("--depth", depth,
                 "dot/png/svg: draw only the first N levels (hidden subtrees are counted on their root; png and svg "
                 "of a big tree default to the levels that fit about 4000 px); html: show N levels, deeper subtrees "
                 "collapsed (default 4)")
      ->transform(count_in(1, 1000));
}

bool tree_output_available(const std::string& format) {
#ifdef BTFORGE_LEAN
  return format == "text" || format == "genome" || format == "json" || format == "dot";
#else
  (void)format;
  return true;
#endif
}

int write_tree_output(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& format,
                      const std::string& output, const std::vector<bt::Status>& status, int max_depth,
                      const std::string& title) {
  const bool to_stdout = output.empty() || output == "-";
  if (!to_stdout && !output_path_ok(output)) return kExitInvalid;
  std::string content;
#ifdef BTFORGE_LEAN
  // png, svg and html are btforge-full's (plan hands them over before it starts).
  if (!tree_output_available(format)) {
    std::cerr << "btforge: error: --format " << format << " is written by btforge-full, not by the lean btforge\n";
    return kExitRuntime;
  }
  (void)title;
  {
#else
  if (format == "png" || format == "svg") {
    if (format == "png" && output.empty()) {
      std::cerr << "btforge: error: --format png needs -o FILE (or -o - for standard output)\n";
      return kExitInvalid;
    }
    bool left_to_right = false;
    if (max_depth == 0) {
      const PictureLayout layout = picture_layout(tree, vocabulary);
      max_depth = layout.depth;
      left_to_right = layout.left_to_right;
      if (max_depth > 0)
        std::cerr << "btforge: note: the picture shows the first " << max_depth << " of " << tree.depth()
                  << " levels of the " << tree.size()
                  << "-node tree (a dashed node counts the nodes it hides); --depth N draws more\n";
    }
    // dot writes to a pipe, never to the user's path: the bytes then go through the same safe
    // write as every other format (devices written through, no torn or planted files).
    std::string diagnostics;
    const std::string error = run_capturing(
        "dot", "-T" + format, bt::to_dot(tree, vocabulary, status, max_depth, left_to_right), content, &diagnostics);
    // dot's own lines ("graph is too large for cairo-renderer bitmaps...") carry btforge's prefix.
    for (std::size_t from = 0; from < diagnostics.size();) {
      const std::size_t end = std::min(diagnostics.find('\n', from), diagnostics.size());
      if (end > from) std::cerr << "btforge: warning: " << diagnostics.substr(from, end - from) << '\n';
      from = end + 1;
    }
    if (!error.empty()) {
      std::cerr << "btforge: error: " << error << '\n';
      return kExitRuntime;
    }
  } else {
#endif
    std::string problem;
    const auto text =
        format == "text"  ? std::optional<std::string>(bt::to_text_view(tree, vocabulary, status))
        : format == "dot" ? std::optional<std::string>(bt::to_dot(tree, vocabulary, status, max_depth))
#ifndef BTFORGE_LEAN
        : format == "html"
            ? std::optional<std::string>(viewer::tree_page(
                  tree, vocabulary, (title.empty() ? "tree" : title) + " (" + std::to_string(tree.size()) + " nodes)",
                  max_depth > 0 ? max_depth : 4))
#endif
            : bt::format_tree(tree, vocabulary, format, &problem);
    if (!problem.empty()) {
      std::cerr << "btforge: error: " << problem << '\n';
      return kExitInvalid;
    }
    if (!text) {
      std::cerr << "btforge: error: unknown tree format '" << format << "'\n";
      return kExitInvalid;
    }
    content = *text;
    if (content.empty() || content.back() != '\n') content += '\n';
    // A tree file over the default input limit is refused by `run --tree` unless it is raised.
    if ((format == "genome" || format == "xml" || format == "json") && content.size() > io::kDefaultMaxInputBytes)
      std::cerr << "btforge: warning: the tree is " << io::size_text(content.size()) << " of " << format
                << ", over the " << io::size_text(io::kDefaultMaxInputBytes)
                << " default input limit: read it back with --max-input-mb " << ((content.size() >> 20) + 1) << '\n';
  }
  if (to_stdout) {
    std::cout.write(content.data(), static_cast<std::streamsize>(content.size()));
    std::cout.flush();
    return std::cout ? kExitOk : kExitRuntime;
  }
  if (std::string error = io::write_file_atomically(output, content); !error.empty()) {
    std::cerr << "btforge: error: " << error << '\n';
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace btforge::cli
