#pragma once
// Episode traces: every status change of every node, stamped with the tick it happened in, and
// written as BehaviorTree.CPP 4's FileLogger2 file (.btlog, replayable in Groot2) or as JSON Lines
// (.jsonl, one change per line, for scripts). Readers for both are in btforge/bt/trace_reader.hpp.
//
// Timestamps are simulated time, tick k (0-based) at k * kTickSeconds after the start time, so
// a trace of a deterministic episode is the same file every run once the start time is fixed.
//
// The .btlog layout, as BT.CPP 4's FileLogger2 writes it (its constructor and writerLoop() in
// src/loggers/bt_file_logger_v2.cpp) and Groot2 reads it:
//   18 bytes  "BTCPP4-FileLogger2" (streamed with <<, no terminating NUL)
//    1 byte   protocol, uint8 1 (streamed as a char, so the byte 0x01, not the digit '1')
//    4 bytes  int32 length N of the XML, little-endian (flatbuffers::WriteScalar)
//    N bytes  the tree XML (BT.CPP's WriteTreeToXML(tree, add_metadata, add_builtin_models),
//             every node with its `_uid`)
//    8 bytes  int64 start time, microseconds since the epoch, little-endian (WriteScalar)
//   then 9-byte records, one per transition:
//    6 bytes  the low 48 bits of the microsecond offset from the start time
//    2 bytes  uint16 node uid
//    1 byte   the status the node changed TO (BT.CPP's callback ignores prev_status: a record
//             stores only the new status, 0 idle, 1 running, 2 success, 3 failure)
// BT.CPP fills a record with memcpy from host integers, i.e. little-endian on the x86/ARM hosts
// Groot2 runs on; we write little-endian explicitly, whatever the host. BT.CPP also logs
// transitions to Idle (enableTransitionToIdle(true)); so do we (the executor reports them).
// Only this layout is written and read: files without the magic and the protocol byte, with
// 8-byte records, are another format (btforge/bt/trace_reader.hpp refuses them by the magic).
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

// One status change: node `node` (pre-order index; its uid is node + 1) went from `from` to `to`
// in tick `tick` (0-based).
struct Transition {
  std::uint64_t tick = 0;
  std::int32_t node = 0;
  Status from = Status::Idle;
  Status to = Status::Idle;
  bool operator==(const Transition& o) const {
    return tick == o.tick && node == o.node && from == o.from && to == o.to;
  }
};

// Microseconds since the epoch, from the system clock: the default start time of a trace.
std::int64_t wall_clock_microseconds();
// Simulated microseconds from the start of the trace to tick `tick` (tick * kTickSeconds).
std::uint64_t tick_offset_microseconds(std::uint64_t tick);

// Collects transitions. Two ways to feed it:
//  - from an episode: sim::EpisodeOptions::on_status_change = recorder.episode_sink();
//  - from a bare Executor: executor.on_status_change = recorder.executor_sink(), and call
//    recorder.end_tick() after every executor.tick(world).
class TraceRecorder {
 public:
  // `start_time_us`: microseconds since the epoch written in the .btlog header; pass a fixed
  // value for reproducible files.
  explicit TraceRecorder(std::int64_t start_time_us = wall_clock_microseconds()) : start_time_us_(start_time_us) {}

  void record(std::uint64_t tick, std::int32_t node, Status from, Status to) {
    transitions_.push_back(Transition{tick, node, from, to});
  }
  // (tick, node, from, to): what sim::EpisodeOptions::on_status_change takes.
  std::function<void(std::uint64_t, std::int32_t, Status, Status)> episode_sink();
  // (node, from, to) at current_tick(): what bt::Executor::on_status_change takes.
  std::function<void(std::int32_t, Status, Status)> executor_sink();
  void end_tick() { ++current_tick_; }
  std::uint64_t current_tick() const { return current_tick_; }

  // Forgets the transitions and starts again at tick 0 (e.g. before the next episode).
  void clear() {
    transitions_.clear();
    current_tick_ = 0;
  }

  std::int64_t start_time_us() const { return start_time_us_; }
  const std::vector<Transition>& transitions() const { return transitions_; }

 private:
  std::int64_t start_time_us_;
  std::uint64_t current_tick_ = 0;
  std::vector<Transition> transitions_;
};

inline constexpr std::string_view kBtlogMagic = "BTCPP4-FileLogger2";
inline constexpr std::uint8_t kBtlogProtocol = 1;
inline constexpr std::size_t kBtlogRecordBytes = 9;

// The .btlog bytes: header with to_btcpp_xml(tree, vocabulary, {node_uids = true}), then one
// record per transition. The tree must be the one that was traced.
std::string btlog_bytes(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Transition>& transitions,
                        std::int64_t start_time_us);
// One JSON object per line and transition, in order:
// {"tick":3,"time":0.3,"node":4,"uid":5,"name":"pick(red,table)","kind":"action","from":"idle","to":"running"}
// `name` is the ground name of a leaf and the genome token of a control node ("s(", "p2(");
// `kind` is the JSON format's type name; `time` is seconds of simulated time since the start.
std::string trace_jsonl(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Transition>& transitions);

enum class TraceFormat { Btlog, Jsonl };
// By extension: ".btlog" or ".jsonl"; nullopt for anything else.
std::optional<TraceFormat> trace_format_for_path(std::string_view path);

// A .btlog's node uids are 16 bits wide (uid = pre-order index + 1): larger trees would wrap.
constexpr std::size_t kMaxBtlogNodes = 65535;
// Why `tree` cannot be recorded to `path`, or an empty string: an unknown extension, or a .btlog
// of a tree over kMaxBtlogNodes nodes. write_trace_file checks it too.
std::string trace_problem(const std::string& path, const Tree& tree);

// Writes the recorder's transitions to `path` in the format its extension names, atomically
// (io::write_file_atomically). Returns an empty string on success, else the reason ("unknown
// trace extension ...", "cannot open PATH for writing: ...", "cannot write PATH: ...").
std::string write_trace_file(const std::string& path, const Tree& tree, const Vocabulary& vocabulary,
                             const TraceRecorder& recorder);

}  // namespace btforge::bt
