#pragma once
// Checkpoints: the RunState after every generation, so a run killed at any moment, even with
// SIGKILL, resumes from its last complete generation. Two files in the run directory:
//   run.journal      JSON Lines, append-only: a line per cache entry that changed and per
//                    generation row. Only appended to, so a generation costs what it added, not
//                    the whole cache again. A number that overflowed is the string "inf",
//                    "-inf" or "nan" (JSON has none). Compacted when it holds more than twice
//                    the cache's entries (plus kCompactSlack lines): rewritten as the cache and
//                    every row, so its size follows the bounded cache, not the generations.
//                    The rewrite goes to run.journal.compact, then checkpoint.json commits it,
//                    then it is renamed over run.journal: a kill at any step leaves a checkpoint
//                    whose hash matches one of the two files, and loading takes that one.
//   checkpoint.json  the rest (config, world and disturbances, RNG state, population, counters)
//                    and the journal's committed length; replaced atomically
//                    (io::write_file_atomically). Version 1 files (before the checksum, and
//                    before the world was recorded) are refused.
// A kill between the journal append and the rename leaves journal bytes past the committed
// length: loading ignores them and the next save truncates them. Plus the SIGINT/SIGTERM flag
// the CLI installs and the GA loop polls.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "btforge/ga/state.hpp"

namespace btforge::ga {

inline constexpr const char* kCheckpointFile = "checkpoint.json";
inline constexpr const char* kJournalFile = "run.journal";
inline constexpr const char* kCompactJournalFile = "run.journal.compact";
// Cache lines a journal may hold beyond twice the cache's entries before it is compacted.
inline constexpr std::size_t kCompactSlack = 64;

// checkpoint.json's content: everything but the cache and the history (those are journaled).
nlohmann::json to_json(const RunState& state);
// Throws nlohmann::json::exception (or std::runtime_error) on a malformed document.
RunState run_state_from_json(const nlohmann::json& j);
// checkpoint.json's text for `body` (to_json's): the body with a last key "checksum", the FNV-1a
// hash (sim::stable_hash) of the text before it. With journal.hash (over the committed journal
// lines) any changed byte of either file is "checkpoint damaged: ..." on loading. A check
// against damage, not a signature: whoever can write the run directory can reseal it.
std::string checkpoint_file_text(const nlohmann::json& body);

// Creates `dir` if needed, appends the cache entries changed since the last save and the new
// history rows to DIR/run.journal, then replaces DIR/checkpoint.json. `sync` fsyncs both (about
// 10 ms on our VM: the GA does it every few seconds, not every generation). Empty string on
// success, else the reason.
std::string save_checkpoint(const std::string& dir, RunState& state, bool sync = true);

struct CheckpointLoad {
  std::optional<RunState> state;
  std::string error;  // why it could not be loaded
};
// Reads checkpoint.json through the input cap (btforge/io/input_file.hpp) and no more of the journal than
// it holds. Checks the checksum (version 2; version 1 files, which have none, are refused, with
// the reason), that every value reads back
// exactly as btforge writes it, and what validate() and the GA need (a generation in range, a
// population of config.population() evaluated genomes, ...); any failure is "checkpoint
// damaged: FILE: why". That the genomes are genomes of the domain is ga::resume's check.
CheckpointLoad load_checkpoint(const std::string& dir);

// SIGINT and SIGTERM set a flag instead of killing the process; the GA finishes (or abandons)
// the current generation, leaves its checkpoint and returns Interrupted. A second signal restores
// the default action, so a second Ctrl-C kills at once.
void install_stop_signal_handlers();
bool stop_requested();
void clear_stop_request();

}  // namespace btforge::ga
