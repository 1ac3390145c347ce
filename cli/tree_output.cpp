#include "cli/tree_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "bt/dot.hpp"
#include "bt/text_view.hpp"
#include "bt/tree_file.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#ifndef BTFORGE_LEAN
#include "cli/external_tools.hpp"
#endif
#include "io/atomic_file.hpp"
#ifndef BTFORGE_LEAN
#include "viewer/page.hpp"
#endif

namespace btforge::cli {

const std::vector<std::string>& tree_output_formats() {
  static const std::vector<std::string> formats = {"text", "genome", "json", "dot", "xml", "png", "svg", "html"};
  return formats;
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
    // dot writes to a pipe, never to the user's path: the bytes then go through the same safe
    // write as every other format (devices written through, no torn or planted files).
    if (std::string error =
            run_capturing("dot", "-T" + format, bt::to_dot(tree, vocabulary, status, max_depth), content);
        !error.empty()) {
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
