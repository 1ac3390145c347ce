#pragma once
// What every subcommand needs: load and ground a domain, read a file, check an output path (output
// files are written with io::write_file_atomically).
// Errors are printed here (the CLI is the only layer that prints) and turned into exit codes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::cli {

struct LoadedDomain {
  model::Grounded grounded;  // owns its lifted domain
  std::vector<model::Diagnostic> warnings;
  const model::Domain& domain() const { return *grounded.domain; }
};

// Loads, validates and grounds; prints every diagnostic to stderr. nullptr on error. `path` is a
// YAML domain, or a PDDL domain when `problem` names its PDDL problem file.
// max_variants: GroundLimits::max_effect_variants, the --max-variants flag.
std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground,
                                          const std::string& problem = "", std::size_t max_variants = 256);

// Whether the domain's physics: section, when it has one, reads; prints its errors (check's own,
// at file:line:col) when not. Every command that reads a domain asks it (plan and show right
// after load_domain, run and compare through world_factory, evolve before it makes its run
// directory; check reports the section itself), so that a domain `check` refuses is refused
// everywhere: the symbolic world takes its skills' ticks from the scene and would fall back to
// one tick per action on a section that does not read (sim::default_timings), and a tree planned
// from it would only meet the error at `run`.
bool scene_reads(const model::Domain& domain);

// Registers the positional DOMAIN [PROBLEM] of every command that reads a domain: a YAML file,
// or a PDDL domain file followed by a PDDL problem file.
void add_domain_arguments(CLI::App& sub, std::string& domain, std::string& problem);

// Reads a whole file (up to io::max_input_bytes) and marks it as an input of this run (no output
// may overwrite it); nullopt (and "PATH: error: REASON" on stderr) when it cannot.
std::optional<std::string> read_file(const std::string& path);

// Whether an output path may be written (io::output_problem); prints the reason when not (the
// caller exits 2). Check before the work, so a long run does not fail at its end.
bool output_path_ok(const std::string& path);

// How the commands name a task: the domain's name, and for PDDL the problem's after it
// ("logistics/two-cities"), since one domain file serves many problems.
std::string task_label(const model::Domain& domain);
// How every JSON output names the task, in one place (docs/file-formats.md "Run files"):
// `domain` (the domain's name) and `domain_file` (the path given), and for PDDL `problem` (the
// problem's name) and `problem_file`; a YAML task has neither of the last two.
nlohmann::json task_json(const model::Domain& domain, const std::string& domain_file, const std::string& problem_file);

// Whether DIR may be the --out run directory of `command` (evolve, compare); prints why not
// (the caller exits 2). "-" is refused: a directory of files has no place on standard output.
bool run_directory_ok(const std::string& command, const std::string& dir);

// True when stderr is a terminal (progress lines go there only then).
bool stderr_is_terminal();

}  // namespace btforge::cli
