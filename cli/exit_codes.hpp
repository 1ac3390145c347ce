#pragma once
// The command contract's exit codes (docs/ARCHITECTURE.md, "The dependency rule").
namespace btforge::cli {
constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;        // I/O, a crashed component
constexpr int kExitInvalid = 2;        // invalid input or usage
constexpr int kExitNoPlan = 3;         // goal unreachable, or the planner gave up
constexpr int kExitInterrupted = 130;  // SIGINT or SIGTERM (io::kExitInterrupted)
}  // namespace btforge::cli
