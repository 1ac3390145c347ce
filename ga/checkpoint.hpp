#pragma once
// Checkpoints: the RunState after every generation, written atomically (a temporary file in the
// same directory, flushed and fsync'ed, then rename()d over checkpoint.json), so a run killed at
// any moment, even with SIGKILL, leaves the last complete generation to resume from. Plus the
// SIGINT/SIGTERM flag the CLI installs and the GA loop checks.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "ga/state.hpp"

namespace btforge::ga {

inline constexpr const char* kCheckpointFile = "checkpoint.json";

nlohmann::json to_json(const RunState& state);
// Throws nlohmann::json::exception (or std::runtime_error) on a malformed document.
RunState run_state_from_json(const nlohmann::json& j);

// Writes `content` to `path` atomically. Empty string on success, else the reason.
std::string write_file_atomically(const std::string& path, const std::string& content);

// Creates `dir` if needed and writes DIR/checkpoint.json. Empty string on success, else the reason.
std::string save_checkpoint(const std::string& dir, const RunState& state);

struct CheckpointLoad {
  std::optional<RunState> state;
  std::string error;  // why it could not be loaded
};
CheckpointLoad load_checkpoint(const std::string& dir);

// SIGINT and SIGTERM set a flag instead of killing the process; the GA finishes (or abandons)
// the current generation, leaves its checkpoint and returns Interrupted. A second signal restores
// the default action, so a second Ctrl-C kills at once.
void install_stop_signal_handlers();
bool stop_requested();
void clear_stop_request();

}  // namespace btforge::ga
