#pragma once
// What every subcommand needs: load and ground a domain, read a tree (output files are written
// with io::write_file_atomically).
// Errors are printed here (the CLI is the only layer that prints) and turned into exit codes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bt/tree.hpp"
#include "model/domain.hpp"
#include "model/grounding.hpp"

namespace btforge::cli {

struct LoadedDomain {
  model::Domain domain;
  model::Grounded grounded;  // points into `domain`: LoadedDomain never moves
  std::vector<model::Diagnostic> warnings;
};

// Loads, validates and grounds; prints every diagnostic to stderr. nullptr on error. `path` is a
// YAML domain, or a PDDL domain when `problem` names its PDDL problem file.
std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground,
                                          const std::string& problem = "");

// Registers the positional DOMAIN [PROBLEM] of every command that reads a domain: a YAML file,
// or a PDDL domain file followed by a PDDL problem file.
void add_domain_arguments(CLI::App& sub, std::string& domain, std::string& problem);

// Reads the tree from --tree FILE (genome text, BT.CPP XML or JSON) or --genome TEXT; prints
// FILE:LINE:COL errors. nullopt on error.
std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text);

// Reads a whole file; nullopt (and a message on stderr) when it cannot.
std::optional<std::string> read_file(const std::string& path);

// True when stderr is a terminal (progress lines go there only then).
bool stderr_is_terminal();

}  // namespace btforge::cli
