#include "btforge/bt/trace_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "btforge/bt/trace.hpp"

namespace btforge::bt {

namespace {

std::uint64_t get_little_endian(std::string_view bytes, std::size_t at, std::size_t count) {
  std::uint64_t value = 0;
  for (std::size_t b = 0; b < count; ++b)
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + b])) << (8 * b);
  return value;
}

BtlogRead fail_at(std::size_t byte, const std::string& message) {
  return BtlogRead{std::nullopt, "byte " + std::to_string(byte) + ": " + message};
}

// Collects the `_uid` attributes of every element under <BehaviorTree>, in document order.
bool collect_uids(const tinyxml2::XMLElement* element, std::vector<std::uint16_t>& uids, std::string& error) {
  for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const char* uid_text = child->Attribute("_uid");
    if (!uid_text) {
      error = "XML line " + std::to_string(child->GetLineNum()) + ": <" + child->Name() + "> has no _uid";
      return false;
    }
    unsigned value = 0;
    if (child->QueryUnsignedAttribute("_uid", &value) != tinyxml2::XML_SUCCESS || value == 0 || value > 0xFFFFu) {
      error = "XML line " + std::to_string(child->GetLineNum()) + ": _uid \"" + uid_text + "\" is not in 1..65535";
      return false;
    }
    uids.push_back(static_cast<std::uint16_t>(value));
    if (!collect_uids(child, uids, error)) return false;
  }
  return true;
}

}  // namespace

std::optional<Status> status_from_name(std::string_view name) {
  for (Status s : {Status::Idle, Status::Running, Status::Success, Status::Failure})
    if (to_string(s) == name) return s;
  return std::nullopt;
}

BtlogRead read_btlog(std::string_view bytes) {
  const std::size_t magic_end = kBtlogMagic.size();
  if (bytes.size() < magic_end || bytes.substr(0, magic_end) != kBtlogMagic)
    return fail_at(0, "not a FileLogger2 file (no \"BTCPP4-FileLogger2\" magic)");
  Btlog log;
  if (bytes.size() < magic_end + 1) return fail_at(magic_end, "file ends before the protocol byte");
  log.protocol = static_cast<std::uint8_t>(bytes[magic_end]);
  if (log.protocol != kBtlogProtocol)
    return fail_at(magic_end, "protocol " + std::to_string(log.protocol) + ", expected 1");
  const std::size_t length_at = magic_end + 1;
  if (bytes.size() < length_at + 4) return fail_at(length_at, "file ends inside the XML length");
  const auto length = static_cast<std::int32_t>(static_cast<std::uint32_t>(get_little_endian(bytes, length_at, 4)));
  const std::size_t xml_at = length_at + 4;
  if (length < 0 || static_cast<std::size_t>(length) > bytes.size() - xml_at)
    return fail_at(length_at, "XML length " + std::to_string(length) + " exceeds the " +
                                  std::to_string(bytes.size() - xml_at) + " bytes that follow");
  log.xml = std::string(bytes.substr(xml_at, static_cast<std::size_t>(length)));
  const std::size_t start_at = xml_at + static_cast<std::size_t>(length);
  if (bytes.size() < start_at + 8) return fail_at(start_at, "file ends inside the start time");
  log.start_time_us = static_cast<std::int64_t>(get_little_endian(bytes, start_at, 8));

  tinyxml2::XMLDocument doc;
  if (doc.Parse(log.xml.data(), log.xml.size()) != tinyxml2::XML_SUCCESS)
    return fail_at(xml_at, std::string("the tree XML does not parse: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.FirstChildElement("root");
  const tinyxml2::XMLElement* tree = root ? root->FirstChildElement("BehaviorTree") : nullptr;
  if (!tree) return fail_at(xml_at, "the tree XML has no <root><BehaviorTree>");
  std::string uid_error;
  if (!collect_uids(tree, log.uids, uid_error)) return fail_at(xml_at, uid_error);
  const std::set<std::uint16_t> known(log.uids.begin(), log.uids.end());
  if (known.size() != log.uids.size()) return fail_at(xml_at, "the tree XML repeats a _uid");

  const std::size_t records_at = start_at + 8;
  const std::size_t record_bytes = bytes.size() - records_at;
  if (record_bytes % kBtlogRecordBytes != 0)
    return fail_at(records_at + record_bytes / kBtlogRecordBytes * kBtlogRecordBytes,
                   std::to_string(record_bytes % kBtlogRecordBytes) + " trailing bytes after the last 9-byte record");
  log.records.reserve(record_bytes / kBtlogRecordBytes);
  for (std::size_t at = records_at; at < bytes.size(); at += kBtlogRecordBytes) {
    BtlogRecord record;
    record.offset_us = get_little_endian(bytes, at, 6);
    record.uid = static_cast<std::uint16_t>(get_little_endian(bytes, at + 6, 2));
    const auto status = static_cast<unsigned char>(bytes[at + 8]);
    if (known.count(record.uid) == 0)
      return fail_at(at + 6, "record names uid " + std::to_string(record.uid) + ", which the XML does not have");
    if (status > static_cast<unsigned char>(Status::Failure))
      return fail_at(at + 8, "status " + std::to_string(status) + " is not 0..3");
    record.status = static_cast<Status>(status);
    log.records.push_back(record);
  }
  return BtlogRead{std::move(log), {}};
}

BtlogRead read_btlog_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BtlogRead{std::nullopt, "cannot open '" + path + "'"};
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_btlog(bytes);
}

JsonlRead read_trace_jsonl(std::string_view text) {
  JsonlRead result;
  std::size_t line_number = 0;
  std::size_t begin = 0;
  const auto fail = [&](const std::string& message) {
    result.lines.clear();
    result.error = "line " + std::to_string(line_number) + ": " + message;
    return result;
  };
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;

    const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return fail("not JSON");
    if (!j.is_object()) return fail("not a JSON object");
    static const std::vector<std::string> keys = {"tick", "time", "node", "uid", "name", "kind", "from", "to"};
    for (const auto& key : keys)
      if (!j.contains(key)) return fail("no \"" + key + "\"");
    if (j.size() != keys.size())
      for (const auto& item : j.items())
        if (std::find(keys.begin(), keys.end(), item.key()) == keys.end())
          return fail("unknown key \"" + item.key() + "\"");
    if (!j["tick"].is_number_unsigned()) return fail("\"tick\" is not a non-negative integer");
    if (!j["time"].is_number()) return fail("\"time\" is not a number");
    if (!j["node"].is_number_integer() || j["node"].get<std::int64_t>() < 0 || j["node"].get<std::int64_t>() > 0xFFFE)
      return fail("\"node\" is not an integer in 0..65534");
    if (!j["uid"].is_number_integer()) return fail("\"uid\" is not an integer");
    if (!j["name"].is_string() || !j["kind"].is_string()) return fail("\"name\" and \"kind\" must be strings");
    if (!j["from"].is_string() || !j["to"].is_string()) return fail("\"from\" and \"to\" must be strings");

    TraceLine t;
    t.tick = j["tick"].get<std::uint64_t>();
    t.time = j["time"].get<double>();
    t.node = j["node"].get<std::int32_t>();
    t.uid = j["uid"].get<std::int32_t>();
    t.name = j["name"].get<std::string>();
    t.kind = j["kind"].get<std::string>();
    const auto from = status_from_name(j["from"].get<std::string>());
    const auto to = status_from_name(j["to"].get<std::string>());
    if (!from || !to) return fail("\"from\"/\"to\" must be idle, running, success or failure");
    t.from = *from;
    t.to = *to;
    if (t.uid != t.node + 1) return fail("\"uid\" " + std::to_string(t.uid) + " is not node + 1");
    if (t.from == t.to) return fail("\"from\" and \"to\" are the same status");
    const double expected_time = static_cast<double>(tick_offset_microseconds(t.tick)) / 1e6;
    if (std::abs(t.time - expected_time) > 1e-9) return fail("\"time\" does not match tick " + std::to_string(t.tick));
    result.lines.push_back(std::move(t));
  }
  return result;
}

}  // namespace btforge::bt
