#include "btforge/bt/tree_file.hpp"

#include <cctype>

#include "btforge/bt/dot.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/text_view.hpp"
#include "btforge/bt/xml.hpp"

namespace btforge::bt {

std::optional<TreeFormat> tree_format_from_name(std::string_view name) {
  if (name == "text") return TreeFormat::Text;
  if (name == "genome") return TreeFormat::Genome;
  if (name == "json") return TreeFormat::Json;
  if (name == "dot") return TreeFormat::Dot;
  if (name == "xml") return TreeFormat::Xml;
  return std::nullopt;
}

std::string_view tree_format_name(TreeFormat format) {
  switch (format) {
    case TreeFormat::Text: return "text";
    case TreeFormat::Genome: return "genome";
    case TreeFormat::Json: return "json";
    case TreeFormat::Dot: return "dot";
    case TreeFormat::Xml: return "xml";
  }
  return "";
}

TreeFormat detect_tree_format(std::string_view content) {
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  for (char c : content) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '<') return TreeFormat::Xml;
    if (c == '{') return TreeFormat::Json;
    break;
  }
  return TreeFormat::Genome;
}

namespace {

// What btforge writes for people only: Graphviz DOT and the text view. Read as genome text they
// would fail on their first word ("unknown leaf 'digraph'"), which says nothing useful.
const char* unreadable_format(std::string_view content) {
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  const std::size_t start = content.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return nullptr;
  content.remove_prefix(start);
  const std::string_view word = content.substr(0, content.find_first_of(" \t\r\n{"));
  if (word == "digraph" || word == "strict" || word == "graph") return "Graphviz DOT";
  if (word == "Sequence" || word == "Fallback" || word == "Parallel") return "btforge's text view";
  return nullptr;
}

}  // namespace

TreeParse load_tree_text(std::string_view content, const Vocabulary& vocabulary) {
  if (const char* format = unreadable_format(content))
    return TreeParse{{},
                     ParseError{0, 0,
                                std::string("this is ") + format +
                                    ", which btforge writes for pictures and reading but cannot read back; give the "
                                    "tree as genome text, BT.CPP XML or JSON (plan and show write them with --format "
                                    "genome, xml or json)"}};
  switch (detect_tree_format(content)) {
#ifdef BTFORGE_LEAN
    // The lean btforge (cli/full_binary.hpp) links no XML reader; it reads no trees either.
    case TreeFormat::Xml: return TreeParse{{}, ParseError{0, 0, "BT.CPP XML is read by btforge-full"}};
#else
    case TreeFormat::Xml: return parse_btcpp_xml(content, vocabulary);
#endif
    case TreeFormat::Json: return parse_json_tree(content, vocabulary);
    default: break;
  }
  // A byte-order mark, as the XML and JSON readers accept it (editors on Windows add one).
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  TreeParse out;
  try {
    GenomeParse genome = parse_genome(content, vocabulary);
    if (genome.ok()) {
      out.tree = std::move(genome.tree);
      return out;
    }
    const GenomeError& e = genome.errors.front();
    out.error = error_at_offset(content, e.offset, "genome token " + std::to_string(e.token + 1) + ": " + e.message);
    out.error->unknown_leaf = e.unknown_leaf;
  } catch (const std::exception& e) {
    out.tree = Tree{};
    out.error = ParseError{0, 0, std::string("cannot read the genome: ") + e.what()};
  }
  return out;
}

std::string format_tree(const Tree& tree, const Vocabulary& vocabulary, TreeFormat format) {
  switch (format) {
    case TreeFormat::Text: return to_text_view(tree, vocabulary);
    case TreeFormat::Genome: return to_genome(tree, vocabulary) + "\n";
    case TreeFormat::Json: return to_json_text(tree, vocabulary);
    case TreeFormat::Dot: return to_dot(tree, vocabulary);
#ifdef BTFORGE_LEAN
    case TreeFormat::Xml: return {};  // the lean front hands --format xml to btforge-full first
#else
    case TreeFormat::Xml: return to_btcpp_xml(tree, vocabulary);
#endif
  }
  return {};
}

std::string write_problem(const Tree& tree, TreeFormat format) {
  if (format == TreeFormat::Text || format == TreeFormat::Dot || tree.empty()) return {};
  const std::size_t limit = format == TreeFormat::Xml ? kMaxXmlTreeDepth : kMaxTreeDepth;
  const auto depth = static_cast<std::size_t>(tree.depth());
  if (depth <= limit) return {};
  return "the tree is " + std::to_string(depth) + " levels deep; " + std::string(tree_format_name(format)) +
         " is read back only up to " + std::to_string(limit) + " levels" +
         (format == TreeFormat::Xml ? " (tinyxml2's nesting limit): write it with --format genome or --format json"
                                    : "");
}

std::optional<std::string> format_tree(const Tree& tree, const Vocabulary& vocabulary, std::string_view format,
                                       std::string* problem) {
  auto f = tree_format_from_name(format);
  if (!f) return std::nullopt;
  if (std::string p = write_problem(tree, *f); !p.empty()) {
    if (problem) *problem = std::move(p);
    return std::nullopt;
  }
  return format_tree(tree, vocabulary, *f);
}

}  // namespace btforge::bt
