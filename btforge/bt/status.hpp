#pragma once
#include <cstdint>
#include <string_view>

namespace btforge::bt {

// The numbering matches BehaviorTree.CPP's FileLogger2 records (0 idle, 1 running, 2 success,
// 3 failure), so traces can store a Status byte as it is.
enum class Status : std::uint8_t { Idle = 0, Running = 1, Success = 2, Failure = 3 };

constexpr std::string_view to_string(Status s) {
  switch (s) {
    case Status::Idle: return "idle";
    case Status::Running: return "running";
    case Status::Success: return "success";
    case Status::Failure: return "failure";
  }
  return "?";
}

}  // namespace btforge::bt
