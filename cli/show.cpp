// btforge show DOMAIN --tree FILE|--genome TEXT --format FORMAT [-o FILE]: convert or draw a tree.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/tree_output.hpp"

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
      ->check(CLI::IsMember(tree_output_formats()));
  sub->add_option("-o,--output", opt->output, "Write to FILE instead of stdout (required for png)");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")->capture_default_str();
  return [opt]() {
    if (opt->tree_file.empty() == opt->genome.empty()) {
      std::cerr << "btforge show: error: give exactly one of --tree FILE or --genome TEXT\n";
      return kExitInvalid;
    }
    auto loaded = load_domain(opt->domain, opt->max_ground);
    if (!loaded) return kExitInvalid;
    auto tree = read_tree(*loaded, opt->tree_file, opt->genome);
    if (!tree) return kExitInvalid;
    return write_tree_output(*tree, loaded->grounded.vocabulary, opt->format, opt->output);
  };
}

}  // namespace btforge::cli
