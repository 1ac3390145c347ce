// btforge show DOMAIN --tree FILE|--genome TEXT --format FORMAT [-o FILE]: convert or draw a tree.
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "bt/dot.hpp"
#include "bt/tree_file.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/external_tools.hpp"

namespace btforge::cli {

CommandRun add_show_command(CLI::App& app) {
  struct Options {
    std::string domain, tree_file, genome, format = "text", output;
    std::size_t max_ground = 10'000'000;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("show", "Print a tree in another format, or draw it");
  sub->add_option("domain", opt->domain, "Domain YAML file")->required();
  sub->add_option("--tree", opt->tree_file, "Tree file: genome text, BT.CPP XML or JSON");
  sub->add_option("--genome", opt->genome, "Tree as genome text");
  sub->add_option("--format", opt->format, "text, genome, json, dot, xml, png or svg")
      ->capture_default_str()
      ->check(CLI::IsMember({"text", "genome", "json", "dot", "xml", "png", "svg"}));
  sub->add_option("-o,--output", opt->output, "Write to FILE instead of stdout (required for png)");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")->capture_default_str();
  return [opt]() {
    if (opt->tree_file.empty() == opt->genome.empty()) {
      std::cerr << "btforge show: error: give exactly one of --tree FILE or --genome TEXT\n";
      return kExitInvalid;
    }
    if (opt->format == "png" && opt->output.empty()) {
      std::cerr << "btforge show: error: --format png needs -o FILE\n";
      return kExitInvalid;
    }
    auto loaded = load_domain(opt->domain, opt->max_ground);
    if (!loaded) return kExitInvalid;
    auto tree = read_tree(*loaded, opt->tree_file, opt->genome);
    if (!tree) return kExitInvalid;
    const bt::Vocabulary& vocabulary = loaded->grounded.vocabulary;

    if (opt->format == "png" || opt->format == "svg") {
      const std::string dot = bt::to_dot(*tree, vocabulary);
      if (opt->output.empty()) {
        const std::string error = run_with_input("dot", "-Tsvg", dot);
        if (!error.empty()) std::cerr << "btforge show: error: " << error << '\n';
        return error.empty() ? kExitOk : kExitRuntime;
      }
      // Render next to the target, then rename: a failed or killed render leaves no torn file.
      const std::string tmp = opt->output + ".tmp." + std::to_string(::getpid());
      std::string error = run_with_input("dot", "-T" + opt->format + " -o " + shell_quote(tmp), dot);
      if (error.empty() && std::rename(tmp.c_str(), opt->output.c_str()) != 0) error = "cannot write " + opt->output;
      if (!error.empty()) {
        std::remove(tmp.c_str());
        std::cerr << "btforge show: error: " << error << '\n';
        return kExitRuntime;
      }
      return kExitOk;
    }
    std::string text = *bt::format_tree(*tree, vocabulary, opt->format);
    if (text.empty() || text.back() != '\n') text += '\n';
    if (opt->output.empty()) {
      std::cout << text;
      return kExitOk;
    }
    return write_file_atomically(opt->output, text) ? kExitOk : kExitRuntime;
  };
}

}  // namespace btforge::cli
