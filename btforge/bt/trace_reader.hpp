#pragma once
// Readers for the traces btforge/bt/trace.hpp writes: BehaviorTree.CPP 4's FileLogger2 (.btlog) and our
// JSON Lines. Both validate what they read and answer with an error message instead of guessing:
// a .btlog error names the byte offset, a JSON Lines error the 1-based line.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btforge/bt/status.hpp"

namespace btforge::bt {

struct BtlogRecord {
  std::uint64_t offset_us = 0;   // from the start time (48 bits in the file)
  std::uint16_t uid = 0;         // the node's `_uid` in the XML
  Status status = Status::Idle;  // the status the node changed to
  bool operator==(const BtlogRecord& o) const { return offset_us == o.offset_us && uid == o.uid && status == o.status; }
};

struct Btlog {
  std::uint8_t protocol = 0;
  std::string xml;
  std::int64_t start_time_us = 0;
  std::vector<BtlogRecord> records;
  // The `_uid` values of the XML's nodes, in document order.
  std::vector<std::uint16_t> uids;
};

struct BtlogRead {
  std::optional<Btlog> log;
  std::string error;  // "byte N: ..." when log is empty
  bool ok() const { return log.has_value(); }
};

// Checks the magic, protocol 1, that the XML parses and numbers its nodes with distinct `_uid`s,
// that the records fill the rest exactly, and that every record names a known uid and a status
// 0..3.
BtlogRead read_btlog(std::string_view bytes);
BtlogRead read_btlog_file(const std::string& path);

struct TraceLine {
  std::uint64_t tick = 0;
  double time = 0.0;
  std::int32_t node = 0;
  std::int32_t uid = 0;
  std::string name;
  std::string kind;
  Status from = Status::Idle;
  Status to = Status::Idle;
};

struct JsonlRead {
  std::vector<TraceLine> lines;
  std::string error;  // "line N: ..." when not ok
  bool ok() const { return error.empty(); }
};

// One object per non-empty line with exactly the keys tick, time, node, uid, name, kind, from,
// to; uid must be node + 1, time the tick's simulated time, from and to status names that differ.
JsonlRead read_trace_jsonl(std::string_view text);

// "idle", "running", "success", "failure"; nullopt otherwise.
std::optional<Status> status_from_name(std::string_view name);

}  // namespace btforge::bt
