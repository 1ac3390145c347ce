#include "cli/tree_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "bt/dot.hpp"
#include "bt/text_view.hpp"
#include "bt/tree_file.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/external_tools.hpp"
#include "io/atomic_file.hpp"
#include "viewer/page.hpp"

namespace btforge::cli {

const std::vector<std::string>& tree_output_formats() {
  static const std::vector<std::string> formats = {"text", "genome", "json", "dot", "xml", "png", "svg", "html"};
  return formats;
}

int write_tree_output(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& format,
                      const std::string& output, const std::vector<bt::Status>& status, int max_depth,
                      const std::string& title) {
  if (format == "png" || format == "svg") {
    if (format == "png" && output.empty()) {
      std::cerr << "btforge: error: --format png needs -o FILE\n";
      return kExitInvalid;
    }
    const std::string dot = bt::to_dot(tree, vocabulary, status, max_depth);
    if (output.empty()) {
      const std::string error = run_with_input("dot", "-Tsvg", dot);
      if (!error.empty()) std::cerr << "btforge: error: " << error << '\n';
      return error.empty() ? kExitOk : kExitRuntime;
    }
    // Render next to the target, then rename: a failed or killed render leaves no torn file.
    const std::string tmp = output + ".tmp." + std::to_string(::getpid());
    std::string error = run_with_input("dot", "-T" + format + " -o " + shell_quote(tmp), dot);
    if (error.empty() && std::rename(tmp.c_str(), output.c_str()) != 0) error = "cannot write " + output;
    if (!error.empty()) {
      std::remove(tmp.c_str());
      std::cerr << "btforge: error: " << error << '\n';
      return kExitRuntime;
    }
    return kExitOk;
  }
  const auto text_or_none = format == "text" ? std::optional<std::string>(bt::to_text_view(tree, vocabulary, status))
                           : format == "dot"  ? std::optional<std::string>(bt::to_dot(tree, vocabulary, status, max_depth))
                           : format == "html" ? std::optional<std::string>(viewer::tree_page(
                                                    tree, vocabulary,
                                                    (title.empty() ? "tree" : title) + " (" + std::to_string(tree.size()) + " nodes)",
                                                    max_depth > 0 ? max_depth : 4))
                                              : bt::format_tree(tree, vocabulary, format);
  if (!text_or_none) {
    std::cerr << "btforge: error: unknown tree format '" << format << "'\n";
    return kExitInvalid;
  }
  std::string text = *text_or_none;
  if (text.empty() || text.back() != '\n') text += '\n';
  if (output.empty()) {
    std::cout << text;
    return kExitOk;
  }
  if (std::string error = io::write_file_atomically(output, text); !error.empty()) {
    std::cerr << "btforge: error: " << error << '\n';
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace btforge::cli
