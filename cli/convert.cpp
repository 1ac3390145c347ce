// btforge convert DOMAIN.pddl PROBLEM.pddl: write the task as a btforge YAML domain.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/text_escape.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"

namespace btforge::cli {

CommandRun add_convert_command(CLI::App& app) {
  struct Options {
    std::string domain, problem, output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("convert", "Write a PDDL domain and problem as a btforge YAML domain");
  sub->add_option("domain", opt->domain, "PDDL domain file")->required();
  sub->add_option("problem", opt->problem, "PDDL problem file")->required();
  sub->add_option("-o,--output", opt->output, "Write the YAML to FILE instead of stdout");
  return [opt]() {
    // -o may name neither input, under any name or link (docs/commands.md "Files and safety").
    io::protect_input(opt->domain);
    io::protect_input(opt->problem);
    if (!opt->output.empty() && opt->output != "-" && !output_path_ok(opt->output)) return kExitInvalid;
    const model::LoadResult loaded = model::load_pddl_files(opt->domain, opt->problem);
    for (const auto& d : loaded.diagnostics) std::cerr << d.str() << '\n';
    if (!loaded.domain) return kExitInvalid;
    if (const std::string why = model::yaml_unwritable(*loaded.domain); !why.empty()) {
      // "FILE:LINE:COL: what" reads as the located error it is.
      for (const std::string& file : {opt->domain, opt->problem})
        if (why.rfind(file + ":", 0) == 0)
          if (const std::size_t at = why.find(": ", file.size()); at != std::string::npos) {
            std::cerr << why.substr(0, at) << ": error: " << why.substr(at + 2) << '\n';
            return kExitInvalid;
          }
      std::cerr << "btforge convert: error: " << why << '\n';
      return kExitInvalid;
    }
    const std::string yaml = model::to_yaml(
        *loaded.domain, "Converted by btforge convert from " + terminal_text(opt->domain) + " and " +
                            terminal_text(opt->problem) + ".\n" +  // a '\r' in a name would end the comment
                            "PDDL semantics: parameters may bind the same object unless 'x != y' says otherwise.");
    if (opt->output.empty() || opt->output == "-") {
      std::cout << yaml;
      return kExitOk;
    }
    if (const std::string error = io::write_file_atomically(opt->output, yaml); !error.empty()) {
      std::cerr << "btforge convert: error: " << error << '\n';
      return kExitRuntime;
    }
    return kExitOk;
  };
}

}  // namespace btforge::cli
