#pragma once
// Targets whose reader takes two texts (a PDDL domain and problem, a checkpoint and its journal)
// read both from one fuzzer input: what precedes the first `marker` line and what follows it, or
// the two halves when there is none. The marker keeps the seeds readable files and lets the
// fuzzer move the cut; the halves let inputs without it still reach the second reader.
#include <string>
#include <string_view>
#include <utility>

namespace btforge::fuzz {

inline std::pair<std::string, std::string> split_input(std::string_view input, std::string_view marker) {
  const std::size_t at = input.find(marker);
  if (at == std::string_view::npos) {
    const std::size_t half = input.size() / 2;
    return {std::string(input.substr(0, half)), std::string(input.substr(half))};
  }
  return {std::string(input.substr(0, at)), std::string(input.substr(at + marker.size()))};
}

}  // namespace btforge::fuzz
