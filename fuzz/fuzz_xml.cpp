// libFuzzer target: BehaviorTree.CPP v4 XML import against the tower3 vocabulary. A parsed tree
// must be structurally valid, and exporting it and importing the export must give it back.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bt/xml.hpp"
#include "fuzz/tower3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const auto& vocabulary = fuzz::tower3().grounded.vocabulary;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  bt::TreeParse parsed = bt::parse_btcpp_xml(text, vocabulary);
  if (!parsed.ok()) {
    fuzz::require(parsed.tree.empty(), "a failed parse returns an empty tree");
    return 0;
  }
  fuzz::require(parsed.tree.structure_error().empty(), "parsed tree is structurally valid");
  fuzz::require(static_cast<std::size_t>(parsed.tree.depth()) <= bt::kMaxTreeDepth, "depth within the import limit");
  fuzz::export_all_formats(parsed.tree, vocabulary);
  const std::string exported = bt::to_btcpp_xml(parsed.tree, vocabulary);
  bt::TreeParse reparsed = bt::parse_btcpp_xml(exported, vocabulary);
  fuzz::require(reparsed.ok(), "exported XML imports");
  fuzz::require(reparsed.tree == parsed.tree, "XML round trip gives the same tree");
  return 0;
}
