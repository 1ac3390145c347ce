// libFuzzer target: the trace readers (btforge/bt/trace_reader.hpp), both on every input: the .btlog
// (FileLogger2) reader and the JSON Lines reader. Neither throws; a refusal names where it is
// ("byte N: ..." within the input, "line N: ..." of a line the input has) and returns nothing; an
// accepted file is what the header promises (distinct uids, records of known uids and statuses)
// and writing what was read gives the same log back, byte for byte for .btlog.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "btforge/bt/status.hpp"
#include "btforge/bt/trace.hpp"
#include "btforge/bt/trace_reader.hpp"
#include "fuzz/require.hpp"

namespace {

using namespace btforge;

// The number at the front of "byte N: ..." or "line N: ...", or -1 when the error has no such
// prefix.
long long error_position(const std::string& error, std::string_view prefix) {
  if (error.compare(0, prefix.size(), prefix) != 0) return -1;
  std::size_t at = prefix.size();
  long long n = 0;
  bool digits = false;
  for (; at < error.size() && error[at] >= '0' && error[at] <= '9' && n < (1LL << 40); ++at, digits = true)
    n = n * 10 + (error[at] - '0');
  if (!digits || error.compare(at, 2, ": ") != 0 || error.size() <= at + 2) return -1;
  return n;
}

void put_little_endian(std::string& out, std::uint64_t value, int count) {
  for (int b = 0; b < count; ++b) out.push_back(static_cast<char>((value >> (8 * b)) & 0xFF));
}

void check_btlog(std::string_view bytes) {
  const bt::BtlogRead read = bt::read_btlog(bytes);
  if (!read.ok()) {
    const long long at = error_position(read.error, "byte ");
    fuzz::require(at >= 0, "a .btlog error starts with \"byte N: \" and says why");
    fuzz::require(static_cast<unsigned long long>(at) <= bytes.size(), "a .btlog error's byte is in the file");
    return;
  }
  const bt::Btlog& log = *read.log;
  fuzz::require(read.error.empty(), "an accepted .btlog has no error");
  fuzz::require(log.protocol == bt::kBtlogProtocol, "protocol 1");
  const std::set<std::uint16_t> uids(log.uids.begin(), log.uids.end());
  fuzz::require(uids.size() == log.uids.size(), "uids are distinct");
  for (const auto& r : log.records) {
    fuzz::require(uids.count(r.uid) == 1, "records name known uids");
    fuzz::require(r.status == bt::Status::Idle || r.status == bt::Status::Running || r.status == bt::Status::Success ||
                      r.status == bt::Status::Failure,
                  "records hold a status");
    fuzz::require(r.offset_us < (1ULL << 48), "offsets are 48 bits");
  }
  std::string again(bt::kBtlogMagic);
  again.push_back(static_cast<char>(log.protocol));
  put_little_endian(again, log.xml.size(), 4);
  again += log.xml;
  put_little_endian(again, static_cast<std::uint64_t>(log.start_time_us), 8);
  for (const auto& r : log.records) {
    put_little_endian(again, r.offset_us, 6);
    put_little_endian(again, r.uid, 2);
    again.push_back(static_cast<char>(r.status));
  }
  fuzz::require(again == bytes, "an accepted .btlog is exactly its header, XML, start time and records");
}

void check_jsonl(std::string_view text) {
  const bt::JsonlRead read = bt::read_trace_jsonl(text);
  if (!read.ok()) {
    const long long line = error_position(read.error, "line ");
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n';
    if (!text.empty() && text.back() != '\n') ++lines;
    fuzz::require(line >= 1, "a JSON Lines error starts with \"line N: \" and says why");
    fuzz::require(static_cast<unsigned long long>(line) <= lines, "a JSON Lines error's line is in the file");
    fuzz::require(read.lines.empty(), "a refused trace returns no lines");
    return;
  }
  std::string again;
  for (const auto& t : read.lines) {
    fuzz::require(t.uid == t.node + 1, "uid is node + 1");
    fuzz::require(t.from != t.to, "a transition changes the status");
    nlohmann::json j{{"tick", t.tick},
                     {"time", t.time},
                     {"node", t.node},
                     {"uid", t.uid},
                     {"name", t.name},
                     {"kind", t.kind},
                     {"from", std::string(bt::to_string(t.from))},
                     {"to", std::string(bt::to_string(t.to))}};
    again += j.dump() + "\n";
  }
  const bt::JsonlRead reread = bt::read_trace_jsonl(again);
  fuzz::require(reread.ok(), "the lines read, written again, read again");
  fuzz::require(reread.lines.size() == read.lines.size(), "the rewritten trace has as many lines");
  for (std::size_t k = 0; k < read.lines.size(); ++k) {
    const auto& a = read.lines[k];
    const auto& b = reread.lines[k];
    fuzz::require(a.tick == b.tick && a.time == b.time && a.node == b.node && a.uid == b.uid && a.name == b.name &&
                      a.kind == b.kind && a.from == b.from && a.to == b.to,
                  "the rewritten trace reads back the same");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  check_btlog(input);
  check_jsonl(input);
  return 0;
}
