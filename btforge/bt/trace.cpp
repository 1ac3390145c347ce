#include "btforge/bt/trace.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/world.hpp"
#include "btforge/bt/xml.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/text.hpp"

namespace btforge::bt {

namespace {

void put_little_endian(std::string& out, std::uint64_t value, int bytes) {
  for (int b = 0; b < bytes; ++b) out.push_back(static_cast<char>((value >> (8 * b)) & 0xFFu));
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::int64_t wall_clock_microseconds() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::uint64_t tick_offset_microseconds(std::uint64_t tick) {
  // An integer tick length keeps offsets exact: tick * 0.1 s in doubles drifts (3 * 0.1 != 0.3).
  static const std::uint64_t tick_us = static_cast<std::uint64_t>(std::llround(kTickSeconds * 1e6));
  return tick * tick_us;
}

std::function<void(std::uint64_t, std::int32_t, Status, Status)> TraceRecorder::episode_sink() {
  return [this](std::uint64_t tick, std::int32_t node, Status from, Status to) { record(tick, node, from, to); };
}

std::function<void(std::int32_t, Status, Status)> TraceRecorder::executor_sink() {
  return [this](std::int32_t node, Status from, Status to) { record(current_tick_, node, from, to); };
}

std::string btlog_bytes(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Transition>& transitions,
                        std::int64_t start_time_us) {
  XmlOptions xml_options;
  xml_options.node_uids = true;
  const std::string xml = to_btcpp_xml(tree, vocabulary, xml_options);

  std::string out;
  out.reserve(kBtlogMagic.size() + 1 + 4 + xml.size() + 8 + kBtlogRecordBytes * transitions.size());
  out.append(kBtlogMagic);
  out.push_back(static_cast<char>(kBtlogProtocol));
  put_little_endian(out, static_cast<std::uint32_t>(static_cast<std::int32_t>(xml.size())), 4);
  out.append(xml);
  put_little_endian(out, static_cast<std::uint64_t>(start_time_us), 8);
  for (const Transition& t : transitions) {
    put_little_endian(out, tick_offset_microseconds(t.tick), 6);
    put_little_endian(out, static_cast<std::uint16_t>(t.node + 1), 2);
    out.push_back(static_cast<char>(t.to));
  }
  return out;
}

std::string trace_jsonl(const Tree& tree, const Vocabulary& vocabulary, const std::vector<Transition>& transitions) {
  std::string out;
  for (const Transition& t : transitions) {
    const Node& node = tree.node(t.node);
    nlohmann::ordered_json line;
    line["tick"] = t.tick;
    line["time"] = static_cast<double>(tick_offset_microseconds(t.tick)) / 1e6;
    line["node"] = t.node;
    line["uid"] = t.node + 1;
    line["name"] = is_leaf(node.kind) ? vocabulary.name(node) : control_token(node);
    line["kind"] = std::string(json_type_name(node.kind));
    line["from"] = std::string(to_string(t.from));
    line["to"] = std::string(to_string(t.to));
    out += io::dump_json(line);
    out += '\n';
  }
  return out;
}

std::optional<TraceFormat> trace_format_for_path(std::string_view path) {
  if (ends_with(path, ".btlog")) return TraceFormat::Btlog;
  if (ends_with(path, ".jsonl")) return TraceFormat::Jsonl;
  return std::nullopt;
}

std::string trace_problem(const std::string& path, const Tree& tree) {
  const auto format = trace_format_for_path(path);
  if (!format) return "unknown trace extension in '" + path + "' (use .btlog or .jsonl)";
  if (*format == TraceFormat::Btlog && tree.size() > kMaxBtlogNodes)
    return path + ": a .btlog numbers nodes with 16 bits, at most " + std::to_string(kMaxBtlogNodes) +
           " nodes; this tree has " + std::to_string(tree.size()) + " (record it as .jsonl)";
  // A .btlog carries the tree as BT.CPP XML, which must read back.
  if (*format == TraceFormat::Btlog)
    if (std::string p = write_problem(tree, TreeFormat::Xml); !p.empty())
      return path + ": " + p + " (record it as .jsonl)";
  return {};
}

std::string write_trace_file(const std::string& path, const Tree& tree, const Vocabulary& vocabulary,
                             const TraceRecorder& recorder) {
  if (std::string p = trace_problem(path, tree); !p.empty()) return p;
  const auto format = trace_format_for_path(path);
  const std::string content = *format == TraceFormat::Btlog
                                  ? btlog_bytes(tree, vocabulary, recorder.transitions(), recorder.start_time_us())
                                  : trace_jsonl(tree, vocabulary, recorder.transitions());
  return io::write_file_atomically(path, content);
}

}  // namespace btforge::bt
