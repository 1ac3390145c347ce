// Traces: the FileLogger2 (.btlog) bytes exactly as BT.CPP 4 lays them out, the round trip
// through the reader, the reader's validation, the JSON Lines writer and reader, and the
// recorder as a bare Executor's sink.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/trace.hpp"
#include "btforge/bt/trace_reader.hpp"
#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_test_vocabulary;

constexpr Status I = Status::Idle;
constexpr Status R = Status::Running;
constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;

Tree genome(const std::string& text, const Vocabulary& v) {
  GenomeParse p = parse_genome(text, v);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.errors[0].message);
  return p.tree;
}

std::string xml_with_uids(const Tree& t, const Vocabulary& v) {
  XmlOptions o;
  o.node_uids = true;
  return to_btcpp_xml(t, v, o);
}

unsigned byte(const std::string& s, std::size_t i) { return static_cast<unsigned char>(s.at(i)); }

// s( f( on(a,b) pick(a,table) ) place(a,b) ): nodes 0..4, uids 1..5.
const char* const kTree = "s( f( on(a,b) pick(a,table) ) place(a,b) )";

TEST(Trace, BtlogHeaderAndRecordBytesFollowFileLogger2) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  const std::vector<Transition> transitions = {{0, 0, I, R}, {3, 4, R, S}};
  const std::int64_t start = 0x0102030405060708;
  const std::string bytes = btlog_bytes(t, v, transitions, start);
  const std::string xml = xml_with_uids(t, v);

  ASSERT_EQ(bytes.size(), 18 + 1 + 4 + xml.size() + 8 + 2 * 9);
  EXPECT_EQ(bytes.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(byte(bytes, 18), 1u);  // protocol: the byte 1, not the digit '1'
  const std::size_t n = xml.size();
  EXPECT_EQ(byte(bytes, 19), n & 0xFF);  // int32 length, little-endian
  EXPECT_EQ(byte(bytes, 20), (n >> 8) & 0xFF);
  EXPECT_EQ(byte(bytes, 21), (n >> 16) & 0xFF);
  EXPECT_EQ(byte(bytes, 22), 0u);
  EXPECT_EQ(bytes.substr(23, n), xml);
  for (int b = 0; b < 8; ++b) EXPECT_EQ(byte(bytes, 23 + n + b), static_cast<unsigned>(8 - b)) << b;  // int64 LE
  const std::size_t r = 23 + n + 8;
  // Record 1: offset 0, uid 1, running.
  EXPECT_EQ(bytes.substr(r, 9), std::string("\0\0\0\0\0\0\x01\0\x01", 9));
  // Record 2: tick 3 = 300000 us = 0x0493E0, uid 5, success.
  EXPECT_EQ(bytes.substr(r + 9, 9), std::string("\xE0\x93\x04\0\0\0\x05\0\x02", 9));
}

TEST(Trace, BtlogRoundTripsThroughTheReader) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  // Tick 50000 is 5e9 us: past 32 bits, so the reader must take all 48.
  const std::vector<Transition> transitions = {{0, 0, I, R}, {0, 1, I, R}, {0, 2, I, F},    {0, 3, I, R},
                                               {1, 3, R, S}, {7, 4, I, F}, {50000, 0, R, I}};
  const std::int64_t start = 1700000000123456;
  const BtlogRead read = read_btlog(btlog_bytes(t, v, transitions, start));
  ASSERT_TRUE(read.ok()) << read.error;
  EXPECT_EQ(read.log->protocol, 1);
  EXPECT_EQ(read.log->xml, xml_with_uids(t, v));
  EXPECT_EQ(read.log->start_time_us, start);
  EXPECT_EQ(read.log->uids, (std::vector<std::uint16_t>{1, 2, 3, 4, 5}));
  ASSERT_EQ(read.log->records.size(), transitions.size());
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const BtlogRecord expected{transitions[k].tick * 100000, static_cast<std::uint16_t>(transitions[k].node + 1),
                               transitions[k].to};
    EXPECT_EQ(read.log->records[k], expected) << k;
  }
  EXPECT_EQ(read.log->records.back().offset_us, 5000000000u);
  // The embedded XML is the tree again.
  const TreeParse back = parse_btcpp_xml(read.log->xml, v);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.tree, t);
}

TEST(Trace, BtlogWithoutRecordsIsValid) {
  const Vocabulary v = make_test_vocabulary();
  const BtlogRead read = read_btlog(btlog_bytes(genome("wait", v), v, {}, 5));
  ASSERT_TRUE(read.ok()) << read.error;
  EXPECT_TRUE(read.log->records.empty());
  EXPECT_EQ(read.log->uids, (std::vector<std::uint16_t>{1}));
}

TEST(Trace, BtlogReaderRejectsDamagedFiles) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  const std::string good = btlog_bytes(t, v, {{0, 0, I, R}}, 42);
  const std::size_t xml_size = xml_with_uids(t, v).size();
  const std::size_t records_at = 23 + xml_size + 8;
  const auto error_of = [](const std::string& bytes) {
    const BtlogRead r = read_btlog(bytes);
    EXPECT_FALSE(r.ok());
    return r.error;
  };

  std::string bad = good;
  bad[0] = 'X';
  EXPECT_EQ(error_of(bad).rfind("byte 0: not a FileLogger2 file", 0), 0u);
  bad = good;
  bad[18] = '1';  // the digit instead of the byte
  EXPECT_EQ(error_of(bad), "byte 18: protocol 49, expected 1");
  bad = good;
  bad[22] = '\x7F';
  EXPECT_EQ(error_of(bad).rfind("byte 19: XML length", 0), 0u);
  EXPECT_EQ(error_of(good.substr(0, 23 + xml_size + 3)),
            "byte " + std::to_string(23 + xml_size) + ": file ends inside the start time");
  EXPECT_EQ(error_of(good.substr(0, good.size() - 1)),
            "byte " + std::to_string(records_at) + ": 8 trailing bytes after the last 9-byte record");
  bad = good;
  bad[records_at + 6] = 6;  // uid 6: the tree has 5 nodes
  EXPECT_EQ(error_of(bad),
            "byte " + std::to_string(records_at + 6) + ": record names uid 6, which the XML does not have");
  bad = good;
  bad[records_at + 8] = 4;
  EXPECT_EQ(error_of(bad), "byte " + std::to_string(records_at + 8) + ": status 4 is not 0..3");
  // A tree XML without _uid (exported without node_uids) cannot be replayed.
  const std::string plain = to_btcpp_xml(t, v);
  std::string no_uids = good.substr(0, 19);
  no_uids += std::string(1, static_cast<char>(plain.size() & 0xFF)) + static_cast<char>((plain.size() >> 8) & 0xFF);
  no_uids += std::string(2, '\0') + plain + std::string(8, '\0');
  EXPECT_NE(error_of(no_uids).find("has no _uid"), std::string::npos);
}

TEST(Trace, JsonlLinesParseAndMatchTheBinaryRecords) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  const std::vector<Transition> transitions = {{0, 0, I, R}, {0, 1, I, R}, {0, 2, I, F},
                                               {0, 3, I, R}, {3, 3, R, I}, {3, 4, I, S}};
  const std::string text = trace_jsonl(t, v, transitions);
  const std::string first = text.substr(0, text.find('\n'));
  EXPECT_EQ(first,
            R"j({"tick":0,"time":0.0,"node":0,"uid":1,"name":"s(","kind":"sequence","from":"idle","to":"running"})j");
  EXPECT_NE(
      text.find(
          R"j({"tick":3,"time":0.3,"node":3,"uid":4,"name":"pick(a,table)","kind":"action","from":"running","to":"idle"})j"),
      std::string::npos)
      << text;

  const JsonlRead lines = read_trace_jsonl(text);
  ASSERT_TRUE(lines.ok()) << lines.error;
  const BtlogRead log = read_btlog(btlog_bytes(t, v, transitions, 0));
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(lines.lines.size(), log.log->records.size());
  for (std::size_t k = 0; k < lines.lines.size(); ++k) {
    const TraceLine& line = lines.lines[k];
    const BtlogRecord& record = log.log->records[k];
    EXPECT_EQ(static_cast<std::uint64_t>(line.time * 1e6 + 0.5), record.offset_us) << k;
    EXPECT_EQ(line.uid, record.uid) << k;
    EXPECT_EQ(line.to, record.status) << k;
    EXPECT_EQ(line.from, transitions[k].from) << k;
    EXPECT_EQ(line.name, is_leaf(t[line.node].kind) ? v.name(t[line.node]) : control_token(t[line.node])) << k;
  }
  EXPECT_EQ(lines.lines[2].kind, "condition");
  EXPECT_EQ(lines.lines[2].name, "on(a,b)");
}

TEST(Trace, JsonlReaderNamesTheBadLine) {
  const auto error_of = [](const std::string& text) { return read_trace_jsonl(text).error; };
  const std::string ok =
      R"j({"tick":1,"time":0.1,"node":2,"uid":3,"name":"x","kind":"action","from":"idle","to":"running"})j";
  EXPECT_EQ(error_of(ok + "\n\n" + ok + "\n"), "");
  EXPECT_EQ(error_of(ok + "\n{"), "line 2: not JSON");
  EXPECT_EQ(
      error_of(R"j({"tick":1,"time":0.1,"node":2,"uid":4,"name":"x","kind":"action","from":"idle","to":"running"})j"),
      "line 1: \"uid\" 4 is not node + 1");
  EXPECT_EQ(
      error_of(R"j({"tick":2,"time":0.1,"node":2,"uid":3,"name":"x","kind":"action","from":"idle","to":"running"})j"),
      "line 1: \"time\" does not match tick 2");
  EXPECT_EQ(
      error_of(R"j({"tick":1,"time":0.1,"node":2,"uid":3,"name":"x","kind":"action","from":"idle","to":"idle"})j"),
      "line 1: \"from\" and \"to\" are the same status");
  EXPECT_EQ(
      error_of(R"j({"tick":1,"time":0.1,"node":2,"uid":3,"name":"x","kind":"action","from":"idle","to":"done"})j"),
      "line 1: \"from\"/\"to\" must be idle, running, success or failure");
  EXPECT_EQ(error_of(R"j({"tick":1,"time":0.1,"node":2,"uid":3,"name":"x","kind":"action","from":"idle"})j"),
            "line 1: no \"to\"");
  EXPECT_EQ(error_of(ok.substr(0, ok.size() - 1) + R"j(,"extra":1})j"), "line 1: unknown key \"extra\"");
}

// Actions return the next scripted status; conditions are fixed.
class ScriptedWorld : public World {
 public:
  std::map<LeafId, bool> condition;
  std::map<LeafId, std::vector<Status>> script;
  bool evaluate(LeafId id) override { return condition[id]; }
  Status start(LeafId id) override { return next(id); }
  Status resume(LeafId id) override { return next(id); }
  void halt(LeafId) override {}
  void advance() override {}

 private:
  Status next(LeafId id) {
    auto& s = script[id];
    if (s.empty()) return Status::Failure;
    const Status front = s.front();
    s.erase(s.begin());
    return front;
  }
};

TEST(Trace, RecorderAsAnExecutorSinkStampsEachTick) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  ScriptedWorld world;
  world.condition[t[2].leaf] = false;   // on(a,b)
  world.script[t[3].leaf] = {R, R, S};  // pick(a,table)
  world.script[t[4].leaf] = {S};        // place(a,b)
  TraceRecorder recorder(7);
  Executor executor(t);
  executor.on_status_change = recorder.executor_sink();
  for (int k = 0; k < 3; ++k) {
    executor.tick(world);
    recorder.end_tick();
  }
  const std::vector<Transition> expected = {
      {0, 0, I, R},
      {0, 1, I, R},
      {0, 2, I, F},
      {0, 3, I, R},  // tick 0: pick starts
      // tick 1: nothing changes (pick still running)
      {2, 0, R, S},
      {2, 1, R, S},
      {2, 3, R, S},
      {2, 4, I, S},  // tick 2: pick and place succeed
  };
  EXPECT_EQ(recorder.transitions(), expected);
  EXPECT_EQ(recorder.current_tick(), 3u);
  EXPECT_EQ(recorder.start_time_us(), 7);
  recorder.clear();
  EXPECT_TRUE(recorder.transitions().empty());
  EXPECT_EQ(recorder.current_tick(), 0u);
}

std::string slurp_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Trace, WriteTraceFileChoosesTheFormatByExtension) {
  EXPECT_EQ(trace_format_for_path("a/b.btlog"), TraceFormat::Btlog);
  EXPECT_EQ(trace_format_for_path("b.jsonl"), TraceFormat::Jsonl);
  EXPECT_FALSE(trace_format_for_path("b.json").has_value());
  EXPECT_FALSE(trace_format_for_path("btlog").has_value());

  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(kTree, v);
  TraceRecorder recorder(99);
  recorder.record(0, 0, I, R);
  recorder.record(4, 3, I, F);
  const std::string dir = ::testing::TempDir();
  const std::string btlog = dir + "btforge_trace_test.btlog";
  const std::string jsonl = dir + "btforge_trace_test.jsonl";
  ASSERT_EQ(write_trace_file(btlog, t, v, recorder), "");
  ASSERT_EQ(write_trace_file(jsonl, t, v, recorder), "");
  EXPECT_EQ(slurp_binary(btlog), btlog_bytes(t, v, recorder.transitions(), 99));
  const BtlogRead from_file = read_btlog_file(btlog);
  ASSERT_TRUE(from_file.ok()) << from_file.error;
  EXPECT_EQ(from_file.log->records.size(), 2u);
  EXPECT_EQ(slurp_binary(jsonl), trace_jsonl(t, v, recorder.transitions()));
  EXPECT_EQ(write_trace_file(dir + "x.txt", t, v, recorder),
            "unknown trace extension in '" + dir + "x.txt' (use .btlog or .jsonl)");
  EXPECT_EQ(write_trace_file(dir + "no/such/dir/x.btlog", t, v, recorder).rfind("cannot open", 0), 0u);
  std::remove(btlog.c_str());
  std::remove(jsonl.c_str());
}

}  // namespace
}  // namespace btforge::bt
