#include "btforge/bt/xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "btforge/io/text.hpp"

namespace btforge::bt {
namespace {

// Sources for the rules below (BehaviorTree.CPP 4.x, github.com/BehaviorTree/BehaviorTree.CPP):
// - src/basic_types.cpp: IsAllowedPortName (non-empty, first character a letter, not reserved),
//   IsReservedAttribute ("name", "ID", "_autoremap" and the pre/post-condition scripts).
// - docs/name_validation_rules.md and findForbiddenChar(): IDs and port names must not contain
//   whitespace, < > & " ' / \ : * ? | . or control characters; an ID must not be "Root".
// - src/bt_factory.cpp: the built-in registration IDs (a user node may not reuse one).
// - src/xml_parsing.cpp (VerifyXML): <root>, at most one <TreeNodesModel>, <BehaviorTree> with
//   exactly one child and an ID that is not a registered node, control nodes with >= 1 child,
//   leaves without children; compact elements must not carry an ID attribute.
constexpr const char* kReservedAttributes[] = {
    "name",       "ID",     "_autoremap", "_description", "__shared_blackboard", "_skipIf", "_successIf",
    "_failureIf", "_while", "_onSuccess", "_onFailure",   "_onHalted",           "_post",
};

// XML structure names and BT.CPP's generic tags: a leaf element with one of these names would
// not be read as our leaf.
constexpr const char* kStructureNames[] = {
    "root",    "Root",      "BehaviorTree", "TreeNodesModel", "include",     "Action",     "Condition",
    "Control", "Decorator", "SubTree",      "input_port",     "output_port", "inout_port",
};

// A message may quote a name or tinyxml2's detail, which hold what the file held: stray bytes
// and control bytes become \xNN, so the message is valid UTF-8 (a JSON error object holds it).
std::string clean_message(std::string_view message) {
  std::string out;
  io::escape_bytes(message, true, std::string::npos, out);
  return out;
}

bool is_ascii_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_ascii_alnum(char c) { return is_ascii_alpha(c) || (c >= '0' && c <= '9'); }

std::string camel_case_id(std::string_view head) {
  // A negated condition "!locked" becomes NotLocked (btforge/bt/vocabulary.hpp kNegationPrefix).
  if (!head.empty() && head[0] == kNegationPrefix) return "Not" + camel_case_id(head.substr(1));
  std::string out;
  bool upper = true;
  for (char c : head) {
    if (is_ascii_alnum(c)) {
      out.push_back(upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c);
      upper = false;
    } else {
      upper = true;  // '_', '-', '.', anything else: a word boundary
    }
  }
  // An XML element name must start with a letter (or '_', which BT.CPP reserves for itself).
  if (out.empty() || !is_ascii_alpha(out[0])) out = "Leaf" + out;
  return out;
}

std::string legal_port_name(std::string_view raw) {
  std::string s;
  for (char c : raw) s.push_back(is_ascii_alnum(c) || c == '_' || c == '-' ? c : '_');
  if (s.empty() || !is_ascii_alpha(s[0])) s = "p" + s;
  if (is_btcpp_reserved_attribute(s)) s += "_";
  return s;
}

std::vector<std::string> legal_ports(const LeafInfo& info) {
  std::vector<std::string> raw = info.port_names;
  if (raw.size() != info.args.size()) {
    raw.clear();
    for (std::size_t k = 0; k < info.args.size(); ++k) raw.push_back("arg" + std::to_string(k + 1));
  }
  std::vector<std::string> out;
  for (const std::string& p : raw) {
    std::string s = legal_port_name(p);
    while (std::find(out.begin(), out.end(), s) != out.end()) s += "_";
    out.push_back(std::move(s));
  }
  return out;
}

const char* element_name(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence: return "ReactiveSequence";
    case NodeKind::Fallback: return "ReactiveFallback";
    case NodeKind::SequenceMemory: return "Sequence";
    case NodeKind::FallbackMemory: return "Fallback";
    case NodeKind::Parallel: return "Parallel";
    case NodeKind::Condition: return "Condition";
    case NodeKind::Action: return "Action";
  }
  return "";
}

std::optional<long> parse_integer(const char* text) {
  if (!text) return std::nullopt;
  std::string_view s(text);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  long value = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return value;
}

std::size_t child_element_count(const tinyxml2::XMLElement* e) {
  std::size_t n = 0;
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) ++n;
  return n;
}

// tinyxml2 gives lines only: the column is where "<TAG" first starts on that line (0 when it
// does not, e.g. a tag split over lines).
// The text of line LINE (1-based), without its newline; empty past the end.
std::string_view line_text(std::string_view xml, std::size_t line) {
  std::size_t start = 0;
  for (std::size_t l = 1; l < line && start != std::string_view::npos; ++l) {
    start = xml.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos) return {};
  return xml.substr(start, std::min(xml.find('\n', start), xml.size()) - start);
}

std::size_t tag_column(std::string_view xml, std::size_t line, std::string_view tag) {
  const std::size_t at = line_text(xml, line).find("<" + std::string(tag));
  return at == std::string_view::npos ? 0 : at + 1;
}

// The column where the attribute NAME starts on that line (the first "NAME=" after a space), 0 when
// it is not found there (an attribute split over lines).
std::size_t attribute_column(std::string_view xml, std::size_t line, std::string_view name) {
  const std::string_view text = line_text(xml, line);
  for (std::size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(text[at - 1]))) continue;
    std::size_t after = at + name.size();
    while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after]))) ++after;
    if (after < text.size() && text[after] == '=') return at + 1;
  }
  return 0;
}

// BT.CPP's pre- and post-condition scripts (kReservedAttributes without name, ID and the
// metadata BT.CPP itself ignores on a leaf).
bool is_btcpp_script_attribute(std::string_view name) {
  return is_btcpp_reserved_attribute(name) && name != "name" && name != "ID" && name != "_autoremap" &&
         name != "_description" && name != "__shared_blackboard";
}

std::string port_list(const std::vector<std::string>& ports) {
  if (ports.empty()) return "(it has no ports)";
  std::string out = "(ports: ";
  for (std::size_t k = 0; k < ports.size(); ++k) out += (k ? ", " : "") + ports[k];
  return out + ")";
}

class XmlReader {
 public:
  XmlReader(const Vocabulary& vocabulary, const BtcppNames& names, std::string_view xml)
      : vocabulary_(vocabulary), names_(names), xml_(xml) {}

  bool read(const tinyxml2::XMLElement* e, int depth);
  std::vector<Node> nodes;
  std::vector<std::int32_t> child_counts;
  std::optional<ParseError> error;

 private:
  bool fail(const tinyxml2::XMLElement* e, std::string message) {
    const auto line = static_cast<std::size_t>(std::max(e->GetLineNum(), 0));
    error = ParseError{line, column_of(line, e->Name()), clean_message(message)};
    return false;
  }
  bool fail(const tinyxml2::XMLAttribute* a, std::string message) {
    const auto line = static_cast<std::size_t>(std::max(a->GetLineNum(), 0));
    error = ParseError{line, attribute_column(xml_, line, a->Name()), clean_message(message)};
    return false;
  }
  std::size_t column_of(std::size_t line, const char* tag) const { return tag_column(xml_, line, tag); }
  // REQUIRED: the ports must all be given (a leaf's), so a missing one is named with an unknown one.
  bool check_attributes(const tinyxml2::XMLElement* e, const std::string& type, const std::vector<std::string>& ports,
                        bool required);
  bool read_parallel_thresholds(const tinyxml2::XMLElement* e, std::size_t index);
  bool read_leaf(const tinyxml2::XMLElement* e, const std::string& type, std::optional<NodeKind> required);

  const Vocabulary& vocabulary_;
  const BtcppNames& names_;
  std::string_view xml_;
};

// tinyxml2 itself refuses documents nested deeper than TINYXML2_MAX_ELEMENT_DEPTH (100 in 9.0),
// so this guard only matters with a tinyxml2 that allows more.
bool XmlReader::read(const tinyxml2::XMLElement* e, int depth) {
  if (static_cast<std::size_t>(depth) > kMaxXmlTreeDepth)
    return fail(e, "tree nested deeper than " + std::to_string(kMaxXmlTreeDepth) + " levels");
  const std::string tag = e->Name();
  std::string type = tag;
  std::optional<NodeKind> required_leaf;
  const char* id_attribute = e->Attribute("ID");
  if (tag == "Control" || tag == "Action" || tag == "Condition") {
    if (!id_attribute) return fail(e, "<" + tag + "> must have the attribute ID");
    type = id_attribute;
    if (tag == "Action") required_leaf = NodeKind::Action;
    if (tag == "Condition") required_leaf = NodeKind::Condition;
  }

  std::optional<NodeKind> control;
  if (!required_leaf) {
    if (type == "ReactiveSequence")
      control = NodeKind::Sequence;
    else if (type == "ReactiveFallback")
      control = NodeKind::Fallback;
    else if (type == "Sequence")
      control = NodeKind::SequenceMemory;
    else if (type == "Fallback")
      control = NodeKind::FallbackMemory;
    else if (type == "Parallel")
      control = NodeKind::Parallel;
  }
  if (control) {
    static const std::vector<std::string> no_ports, parallel_ports = {"success_count", "failure_count"};
    if (!check_attributes(e, type, *control == NodeKind::Parallel ? parallel_ports : no_ports, false)) return false;
    if (child_element_count(e) == 0) return fail(e, "<" + type + "> must have 1 or more children");
    const std::size_t index = nodes.size();
    nodes.push_back(Node::control(*control));
    child_counts.push_back(0);
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (!read(c, depth + 1)) return false;
      ++child_counts[index];
    }
    if (*control == NodeKind::Parallel) return read_parallel_thresholds(e, index);
    return true;
  }
  if (tag == "Control") return fail(e, "control node '" + type + "' has no btforge equivalent");
  if (!required_leaf) {
    const auto& builtins = btcpp_builtin_node_ids();
    if (std::find(builtins.begin(), builtins.end(), type) != builtins.end())
      return fail(e, "BehaviorTree.CPP node <" + type + "> has no btforge equivalent");
    if (id_attribute) return fail(e, "attribute ID is not allowed in <" + type + "> (compact form)");
  }
  return read_leaf(e, type, required_leaf);
}

// BT.CPP's XMLParser (src/xml_parsing.cpp) refuses an attribute that IsAllowedPortName() (it
// starts with a letter and is not name/ID) but the node's model does not declare, and keeps the
// other ones (`_uid`, ...) as metadata. Scripts are refused here: btforge does not run them.
bool XmlReader::check_attributes(const tinyxml2::XMLElement* e, const std::string& type,
                                 const std::vector<std::string>& ports, bool required) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (is_btcpp_script_attribute(name))
      return fail(a, "<" + type + ">: the script attribute '" + name +
                         "' has no btforge equivalent (btforge runs no BT.CPP scripts)");
    if (name.empty() || !is_ascii_alpha(name[0]) || is_btcpp_reserved_attribute(name)) continue;
    if (std::find(ports.begin(), ports.end(), name) != ports.end()) continue;
    std::vector<std::string> missing;
    for (const std::string& port : ports)
      if (required && !e->Attribute(port.c_str())) missing.push_back("'" + port + "'");
    std::string message = "<" + type + "> has no port " + shown_token(name);
    if (missing.size() == 1) message += " and misses the port " + missing[0];
    if (missing.size() > 1) {
      message += " and misses the ports ";
      for (std::size_t k = 0; k < missing.size(); ++k) message += (k ? ", " : "") + missing[k];
    }
    return fail(a, message + " " + port_list(ports));
  }
  return true;
}

bool XmlReader::read_parallel_thresholds(const tinyxml2::XMLElement* e, std::size_t index) {
  const long n = child_counts[index];
  long success = -1, failure = 1;  // BT.CPP's defaults (include/behaviortree_cpp/controls/parallel_node.h)
  if (const char* s = e->Attribute("success_count")) {
    auto v = parse_integer(s);
    if (!v) return fail(e, std::string("success_count=\"") + s + "\" is not an integer");
    success = *v;
  }
  if (const char* f = e->Attribute("failure_count")) {
    auto v = parse_integer(f);
    if (!v) return fail(e, std::string("failure_count=\"") + f + "\" is not an integer");
    failure = *v;
  }
  // Negative counts count from the end, as Python indexes: -1 is all children.
  const long m = success < 0 ? n + success + 1 : success;
  const long fails = failure < 0 ? n + failure + 1 : failure;
  if (m < 1 || m > n)
    return fail(e, "Parallel success_count=" + std::to_string(success) + " is not in 1.." + std::to_string(n) +
                       " for " + std::to_string(n) + " children");
  if (fails != n - m + 1)
    return fail(e, "Parallel failure_count=" + std::to_string(failure) + " cannot be represented: btforge's Parallel(" +
                       std::to_string(m) + ") of " + std::to_string(n) +
                       " children fails when more than N-M fail, i.e. failure_count=" + std::to_string(n - m + 1));
  nodes[index].threshold = success == -1 ? 0 : static_cast<std::int32_t>(m);
  return true;
}

bool XmlReader::read_leaf(const tinyxml2::XMLElement* e, const std::string& type, std::optional<NodeKind> required) {
  if (child_element_count(e) != 0) return fail(e, "leaf <" + shown_token(type, false) + "> must not have children");
  // BT.CPP runs a leaf by its ID and ports, so those decide; `name` is only a label for it, and
  // one that names another leaf (or nothing) is an error, not a second way to say which leaf.
  const char* name = e->Attribute("name");
  const BtcppNames::Model* model = names_.find_id(type);
  if (!model) {
    std::string message = "unknown node <" + shown_token(type, false) + ">";
    if (name) message += " with name " + shown_token(name) + " (no leaf of the domain has this ID)";
    return fail(e, message);
  }
  if (!check_attributes(e, type, model->ports, true)) return false;
  std::string ground = model->head;
  if (!model->ports.empty()) {
    ground += '(';
    for (std::size_t k = 0; k < model->ports.size(); ++k) {
      const char* value = e->Attribute(model->ports[k].c_str());
      if (!value) return fail(e, "<" + type + "> misses the port '" + model->ports[k] + "'");
      // tinyxml2 keeps the value's spaces, and so does BT.CPP when it hands it to the node; the
      // vocabulary would drop them (canonical_leaf_name) and judge another leaf.
      const std::string_view v(value);
      if (std::any_of(v.begin(), v.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
        return fail(e->FindAttribute(model->ports[k].c_str()),
                    "port " + model->ports[k] + "=\"" + value + "\" of <" + type +
                        "> has spaces in its value; BT.CPP hands the value to the node as it is: write " +
                        model->ports[k] + "=\"" + canonical_leaf_name(v) + "\"");
      if (k) ground += ',';
      ground += value;
    }
    ground += ')';
  }
  std::optional<Node> leaf = vocabulary_.find(ground);
  if (!leaf && model->ports.empty()) leaf = vocabulary_.find(ground + "()");
  if (!leaf) {
    fail(e, unknown_leaf_message(ground, vocabulary_));
    error->unknown_leaf = ground;
    return false;
  }
  if (name) {
    const std::optional<Node> named = vocabulary_.find(name);
    if (!named || !(*named == *leaf))
      return fail(e, "name=" + shown_token(name) + " contradicts <" + type + "> and its ports, which are the leaf '" +
                         vocabulary_.name(*leaf) + "' (BT.CPP runs a node by its ID and ports)");
  }
  if (required && leaf->kind != *required)
    return fail(e, "'" + vocabulary_.name(*leaf) + "' is " +
                       (leaf->kind == NodeKind::Action ? "an action" : "a condition") + ", not " +
                       (*required == NodeKind::Action ? "an action" : "a condition"));
  nodes.push_back(*leaf);
  child_counts.push_back(0);
  return true;
}

TreeParse fail_at(int line, std::string message) {
  TreeParse out;
  out.error = ParseError{static_cast<std::size_t>(std::max(line, 0)), 0, clean_message(message)};
  return out;
}

// The first element that opens `depth_limit` deep (the root is 1 deep), with its line and column;
// else, an element whose end tag never comes (a truncated file): the innermost one still open at
// the end of the text. tinyxml2 reports the latter as a bare XML_ERROR_PARSING, the former
// (nesting too deep) with a line only.
struct OpenElement {
  std::string name;
  std::size_t line = 0, column = 0;
};
std::optional<OpenElement> unclosed_element(std::string_view xml,
                                            std::size_t depth_limit = std::numeric_limits<std::size_t>::max()) {
  std::vector<OpenElement> open;
  std::size_t line = 1, line_start = 0;
  auto skip_to = [&](std::size_t from, std::string_view end) {
    const std::size_t at = xml.find(end, from);
    return at == std::string_view::npos ? xml.size() : at + end.size();
  };
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    const std::size_t tag_line = line, tag_column = i - line_start + 1;
    std::size_t end;
    if (xml.substr(i, 4) == "<!--") {
      end = skip_to(i, "-->");
    } else if (xml.substr(i, 9) == "<![CDATA[") {
      end = skip_to(i, "]]>");
    } else if (xml.substr(i, 2) == "<?" || xml.substr(i, 2) == "<!") {
      end = skip_to(i, ">");
    } else {
      const bool closing = xml.substr(i, 2) == "</";
      std::size_t n = i + (closing ? 2 : 1);
      const std::size_t name_start = n;
      while (n < xml.size() && !std::isspace(static_cast<unsigned char>(xml[n])) && xml[n] != '>' && xml[n] != '/') ++n;
      const std::string name(xml.substr(name_start, n - name_start));
      char quote = 0;
      while (n < xml.size() && (quote || xml[n] != '>')) {
        if (quote && xml[n] == quote)
          quote = 0;
        else if (!quote && (xml[n] == '"' || xml[n] == '\''))
          quote = xml[n];
        ++n;
      }
      if (n >= xml.size()) return OpenElement{name, tag_line, tag_column};  // the tag itself is cut
      end = n + 1;
      if (closing) {
        if (!open.empty() && open.back().name == name) open.pop_back();
      } else if (xml[n - 1] != '/') {
        open.push_back({name, tag_line, tag_column});
        if (open.size() >= depth_limit) return open.back();
      }
    }
    for (std::size_t k = i; k < end && k < xml.size(); ++k)
      if (xml[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
    i = end;
  }
  if (open.empty()) return std::nullopt;
  return open.back();
}

// tinyxml2's ErrorStr() is "Error=XML_ERROR_... ErrorID=N (0xN) Line number=L: DETAIL", written
// for its developers; a user editing a tree by hand wants the element and what is wrong with it.
TreeParse xml_syntax_error(const tinyxml2::XMLDocument& doc, std::string_view xml) {
  const int line = doc.ErrorLineNum();
  const char* raw = doc.ErrorStr();
  std::string detail = raw ? raw : "";
  if (const std::size_t colon = detail.find(": "); colon != std::string::npos) {
    detail.erase(0, colon + 2);
  } else {
    detail.clear();
  }
  std::string element;
  if (const std::string key = "XMLElement name="; detail.rfind(key, 0) == 0) element = detail.substr(key.size());
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = element.empty()
                 ? "an element is closed by another element's end tag"
                 : "<" + element + "> is closed by another element's end tag: '/>' or '</" + element + ">' is missing";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      what = element.empty() ? "an element is not closed" : "<" + element + "> is not closed or not well formed";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "an attribute is not well formed (name=\"value\")"; break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the document is empty"; break;
    case tinyxml2::XML_ERROR_PARSING:
      if (const std::optional<OpenElement> open = unclosed_element(xml)) {
        TreeParse out = fail_at(static_cast<int>(open->line), "XML syntax: the file ends inside <" + open->name +
                                                                  ">: its end tag </" + open->name +
                                                                  "> (or '/>') is missing; is the file cut short?");
        out.error->column = open->column;
        return out;
      }
      what = detail.empty() ? "the document is not well formed" : detail;
      break;
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      // tinyxml2 stops at the element that opens TINYXML2_MAX_ELEMENT_DEPTH - 1 deep; where the
      // scan finds it on another line than tinyxml2 says, the first tag on tinyxml2's line.
      what = detail.empty() ? "elements are nested too deep" : detail;
      if (const std::optional<OpenElement> deep =
              unclosed_element(xml, static_cast<std::size_t>(TINYXML2_MAX_ELEMENT_DEPTH - 1));
          deep && deep->line == static_cast<std::size_t>(line)) {
        TreeParse out = fail_at(line, "XML syntax: " + what + " (<" + deep->name + "> here is " +
                                          std::to_string(TINYXML2_MAX_ELEMENT_DEPTH - 1) + " deep)");
        out.error->column = deep->column;
        return out;
      }
      if (line > 0) {
        TreeParse out = fail_at(line, "XML syntax: " + what);
        const std::size_t at = line_text(xml, static_cast<std::size_t>(line)).find('<');
        out.error->column = at == std::string_view::npos ? 0 : at + 1;
        return out;
      }
      break;
    default: what = detail.empty() ? std::string(doc.ErrorName()) : detail; break;
  }
  TreeParse out = fail_at(line, "XML syntax: " + what);
  if (!element.empty() && line > 0) out.error->column = tag_column(xml, static_cast<std::size_t>(line), element);
  return out;
}

TreeParse parse_xml_impl(std::string_view xml, const Vocabulary& vocabulary) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return xml_syntax_error(doc, xml);
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) return fail_at(0, "no root element");
  // tinyxml2 gives lines only: the columns are found in the text (tag_column, attribute_column).
  const auto at_element = [xml](const tinyxml2::XMLElement* e, std::string message) {
    TreeParse out = fail_at(e->GetLineNum(), std::move(message));
    out.error->column = tag_column(xml, out.error->line, e->Name());
    return out;
  };
  const auto at_attribute = [xml](const tinyxml2::XMLAttribute* a, std::string message) {
    TreeParse out = fail_at(a->GetLineNum(), std::move(message));
    out.error->column = attribute_column(xml, out.error->line, a->Name());
    return out;
  };
  if (std::string_view(root->Name()) != "root") return at_element(root, "the root element must be <root>");
  if (const tinyxml2::XMLAttribute* format = root->FindAttribute("BTCPP_format");
      format && std::string_view(format->Value()) != "4")
    return at_attribute(format, std::string("BTCPP_format=\"") + format->Value() + "\": only version 4 is supported");
  if (auto* model = root->FirstChildElement("TreeNodesModel"); model && model->NextSiblingElement("TreeNodesModel"))
    return at_element(model->NextSiblingElement("TreeNodesModel"), "only a single <TreeNodesModel> is supported");

  const tinyxml2::XMLElement* tree = nullptr;
  std::size_t tree_count = 0;
  for (auto* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree")) ++tree_count;
  if (const char* main = root->Attribute("main_tree_to_execute")) {
    for (auto* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
      if (const char* id = t->Attribute("ID"); id && std::string_view(id) == main) tree = t;
    if (!tree)
      return at_attribute(root->FindAttribute("main_tree_to_execute"),
                          std::string("main_tree_to_execute=\"") + main + "\" names no <BehaviorTree>");
  } else {
    // At the second tree when there are more, else at the root.
    const tinyxml2::XMLElement* first = root->FirstChildElement("BehaviorTree");
    if (tree_count != 1)
      return at_element(tree_count > 1 ? first->NextSiblingElement("BehaviorTree") : root,
                        "without main_tree_to_execute the file must hold exactly one <BehaviorTree>, it holds " +
                            std::to_string(tree_count));
    tree = first;
  }
  if (child_element_count(tree) != 1) return at_element(tree, "<BehaviorTree> must have exactly 1 child");
  const char* tree_id = tree->Attribute("ID");

  const BtcppNames names(vocabulary, tree_id ? tree_id : "MainTree");
  XmlReader reader(vocabulary, names, xml);
  if (!reader.read(tree->FirstChildElement(), 1)) {
    TreeParse out;
    out.error = std::move(reader.error);
    return out;
  }
  TreeParse out;
  out.tree = Tree::from_preorder(std::move(reader.nodes), reader.child_counts);
  if (std::string problem = out.tree.structure_error(); !problem.empty()) {
    out.tree = Tree{};
    out.error = at_element(tree, "invalid tree: " + problem).error;
  }
  return out;
}

}  // namespace

bool is_btcpp_forbidden_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x80) return false;  // UTF-8 multibyte sequences are allowed
  if (u < 32 || u == 127) return true;
  static constexpr std::string_view forbidden = " \t\n\r<>&\"'/\\:*?|.";
  return forbidden.find(c) != std::string_view::npos;
}

bool is_valid_btcpp_id(std::string_view id) {
  if (id.empty() || id == "Root") return false;
  return std::none_of(id.begin(), id.end(), is_btcpp_forbidden_char);
}

bool is_btcpp_reserved_attribute(std::string_view name) {
  return std::any_of(std::begin(kReservedAttributes), std::end(kReservedAttributes),
                     [&](const char* r) { return name == r; });
}

bool is_valid_btcpp_port_name(std::string_view port) {
  if (port.empty() || !is_ascii_alpha(port[0])) return false;
  if (is_btcpp_reserved_attribute(port)) return false;
  return std::none_of(port.begin(), port.end(), is_btcpp_forbidden_char);
}

const std::vector<std::string>& btcpp_builtin_node_ids() {
  // BehaviorTreeFactory's constructor (src/bt_factory.cpp) plus names of older/newer 4.x releases.
  static const std::vector<std::string> ids = {
      "Fallback",
      "AsyncFallback",
      "Sequence",
      "AsyncSequence",
      "SequenceWithMemory",
      "SequenceStar",
      "FallbackStar",
      "Parallel",
      "ParallelAll",
      "ParallelFirst",
      "ReactiveSequence",
      "ReactiveFallback",
      "IfThenElse",
      "WhileDoElse",
      "Inverter",
      "RetryUntilSuccessful",
      "KeepRunningUntilFailure",
      "Repeat",
      "Timeout",
      "Delay",
      "RunOnce",
      "ForceSuccess",
      "ForceFailure",
      "AlwaysSuccess",
      "AlwaysFailure",
      "Script",
      "ScriptCondition",
      "SetBlackboard",
      "Sleep",
      "UnsetBlackboard",
      "SubTree",
      "Precondition",
      "Switch2",
      "Switch3",
      "Switch4",
      "Switch5",
      "Switch6",
      "LoopInt",
      "LoopBool",
      "LoopDouble",
      "LoopString",
      "WasEntryUpdated",
      "SkipUnlessUpdated",
      "WaitValueUpdate",
      "ManualSelector",
      "TryCatch",
      "Finally",
      "EntryUpdated",
  };
  return ids;
}

BtcppNames::BtcppNames(const Vocabulary& vocabulary, std::string_view tree_id) {
  std::vector<std::string> taken = btcpp_builtin_node_ids();
  taken.insert(taken.end(), std::begin(kStructureNames), std::end(kStructureNames));
  taken.emplace_back(tree_id);
  auto is_taken = [&](const std::string& id) { return std::find(taken.begin(), taken.end(), id) != taken.end(); };

  using Key = std::tuple<NodeKind, std::string, std::vector<std::string>>;
  std::map<Key, std::size_t> by_key;
  auto model_of = [&](NodeKind kind, const LeafInfo& info) {
    std::vector<std::string> raw_ports = info.port_names;
    raw_ports.resize(info.args.size());
    Key key{kind, info.head.empty() ? info.name : info.head, raw_ports};
    auto it = by_key.find(key);
    if (it != by_key.end()) return it->second;
    Model m;
    m.kind = kind;
    m.head = std::get<1>(key);
    m.ports = legal_ports(info);
    const std::string base = camel_case_id(m.head);
    m.id = base;
    for (int k = 2; is_taken(m.id); ++k) m.id = base + "_" + std::to_string(k);
    taken.push_back(m.id);
    models_.push_back(std::move(m));
    by_key.emplace(std::move(key), models_.size() - 1);
    return models_.size() - 1;
  };
  for (const LeafInfo& info : vocabulary.conditions()) condition_model_.push_back(model_of(NodeKind::Condition, info));
  for (const LeafInfo& info : vocabulary.actions()) action_model_.push_back(model_of(NodeKind::Action, info));
}

const BtcppNames::Model* BtcppNames::find_id(std::string_view id) const {
  for (const Model& m : models_)
    if (m.id == id) return &m;
  return nullptr;
}

std::string to_btcpp_xml(const Tree& tree, const Vocabulary& vocabulary, const XmlOptions& options) {
  const BtcppNames names(vocabulary, options.tree_id);
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  root->SetAttribute("main_tree_to_execute", options.tree_id.c_str());
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* behavior_tree = doc.NewElement("BehaviorTree");
  behavior_tree->SetAttribute("ID", options.tree_id.c_str());
  root->InsertEndChild(behavior_tree);

  std::vector<const BtcppNames::Model*> used;                        // in order of first use
  std::vector<std::pair<tinyxml2::XMLElement*, std::int32_t>> open;  // element, subtree end
  const auto& nodes = tree.nodes();
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(nodes.size()); ++i) {
    while (!open.empty() && open.back().second <= i) open.pop_back();
    tinyxml2::XMLElement* parent = open.empty() ? behavior_tree : open.back().first;
    const Node& node = nodes[i];
    tinyxml2::XMLElement* element = nullptr;
    if (is_control(node.kind)) {
      element = doc.NewElement(element_name(node.kind));
      if (node.kind == NodeKind::Parallel) {
        const std::int32_t n = tree.child_count(i);
        const std::int32_t m = node.threshold == 0 ? n : node.threshold;
        // -1 is BT.CPP's "all children": keeps `p(` apart from `pN(` through a round trip.
        element->SetAttribute("success_count", node.threshold == 0 ? -1 : m);
        element->SetAttribute("failure_count", n - m + 1);
      }
      if (options.node_uids) element->SetAttribute("_uid", i + 1);
      open.emplace_back(element, i + node.size);
    } else {
      const LeafInfo& info = vocabulary.info(node);
      const std::string& id = names.id(node);
      const auto& ports = names.ports(node);
      element = doc.NewElement(id.c_str());
      element->SetAttribute("name", info.name.c_str());
      if (options.node_uids) element->SetAttribute("_uid", i + 1);
      for (std::size_t k = 0; k < ports.size() && k < info.args.size(); ++k)
        element->SetAttribute(ports[k].c_str(), info.args[k].c_str());
      const BtcppNames::Model* model = names.find_id(id);
      if (std::find(used.begin(), used.end(), model) == used.end()) used.push_back(model);
    }
    parent->InsertEndChild(element);
  }

  tinyxml2::XMLElement* model_root = doc.NewElement("TreeNodesModel");
  for (const BtcppNames::Model* model : used) {
    tinyxml2::XMLElement* declaration = doc.NewElement(element_name(model->kind));
    declaration->SetAttribute("ID", model->id.c_str());
    for (const std::string& port : model->ports) {
      tinyxml2::XMLElement* port_element = doc.NewElement("input_port");
      port_element->SetAttribute("name", port.c_str());
      port_element->SetAttribute("type", "std::string");
      declaration->InsertEndChild(port_element);
    }
    model_root->InsertEndChild(declaration);
  }
  root->InsertEndChild(model_root);

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  if (static_cast<std::size_t>(printer.CStrSize()) <= kMaxIndentedTreeBytes) return std::string(printer.CStr());
  tinyxml2::XMLPrinter compact(nullptr, true);
  doc.Print(&compact);
  return std::string(compact.CStr()) + "\n";
}

TreeParse parse_btcpp_xml(std::string_view xml, const Vocabulary& vocabulary) {
  try {
    return parse_xml_impl(xml, vocabulary);
  } catch (const std::exception& e) {
    return fail_at(0, std::string("cannot read the XML: ") + e.what());
  } catch (...) {
    return fail_at(0, "cannot read the XML");
  }
}

}  // namespace btforge::bt
