#pragma once
// BehaviorTree.CPP v4 XML, export and import.
//
// Export writes
//   <root BTCPP_format="4" main_tree_to_execute="MainTree">
//     <BehaviorTree ID="MainTree"> ...one node... </BehaviorTree>
//     <TreeNodesModel> <Condition ID="On"><input_port name="x"/>...</Condition> ... </TreeNodesModel>
//   </root>
// with memoryless Sequence/Fallback as ReactiveSequence/ReactiveFallback, memory ones as BT.CPP's
// Sequence/Fallback (both resume from the running child and reset on Success/Failure, see
// BehaviorTree.CPP src/controls/sequence_node.cpp), Parallel(M) as
// <Parallel success_count="M" failure_count="N-M+1"> (`p(` writes success_count="-1", BT.CPP's
// "all children"), and leaves in compact form: <On name="on(a,b)" x="a" s="b"/>.
//
// Known semantic differences to BT.CPP 4 (src/controls/parallel_node.cpp): BT.CPP's Parallel
// remembers children that already returned Success or Failure and does not tick them again until
// the Parallel itself finishes, and it decides after each child (so later children are not ticked
// in the tick that reaches a threshold). Our Parallel is the thesis's: every child is ticked every
// tick and the counts are of this tick. For trees whose Parallel children are actions that, once
// finished, stay finished, both agree.
//
// Import accepts what export writes, plus the explicit forms <Action ID=..>, <Condition ID=..>,
// <Control ID=..>. A leaf is found by its `name` attribute (a ground name of the vocabulary) or,
// failing that, by its ID and ports. Errors are values with the XML line.
#include <string>
#include <string_view>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt {

struct XmlOptions {
  std::string tree_id = "MainTree";  // BehaviorTree ID and main_tree_to_execute
  // Adds _uid="k" to every tree node, k = pre-order index + 1 (what Groot2's FileLogger2 replay
  // expects). BT.CPP ignores attributes that start with '_' and are not reserved.
  bool node_uids = false;
};

std::string to_btcpp_xml(const Tree& tree, const Vocabulary& vocabulary, const XmlOptions& options = {});
TreeParse parse_btcpp_xml(std::string_view xml, const Vocabulary& vocabulary);

// The BT.CPP registration IDs and port names of a vocabulary's leaves. An ID is the CamelCase
// head ("hand_empty" -> "HandEmpty"); it avoids BT.CPP's built-in node names, the XML structure
// names, the tree ID and the characters BT.CPP forbids, and leaves that differ in kind or ports
// get distinct IDs ("On", "On_2"). Ports are LeafInfo::port_names, made legal for BT.CPP (not
// `name`/`ID`, start with a letter, no forbidden characters).
class BtcppNames {
 public:
  BtcppNames(const Vocabulary& vocabulary, std::string_view tree_id);

  const std::string& id(const Node& leaf) const { return model(leaf).id; }
  const std::vector<std::string>& ports(const Node& leaf) const { return model(leaf).ports; }

  struct Model {
    std::string id;
    NodeKind kind = NodeKind::Condition;
    std::string head;
    std::vector<std::string> ports;
  };
  const std::vector<Model>& models() const { return models_; }
  // The model with this ID, or nullptr.
  const Model* find_id(std::string_view id) const;

 private:
  const Model& model(const Node& leaf) const {
    return models_[leaf.kind == NodeKind::Condition ? condition_model_[leaf.leaf] : action_model_[leaf.leaf]];
  }
  std::vector<Model> models_;
  std::vector<std::size_t> condition_model_, action_model_;
};

// BT.CPP's rules, from its sources (see xml.cpp): a registration ID may not be empty, "Root", or
// contain a forbidden character; a port name must start with a letter, contain no forbidden
// character and not be a reserved attribute.
bool is_btcpp_forbidden_char(char c);
bool is_valid_btcpp_id(std::string_view id);
bool is_valid_btcpp_port_name(std::string_view port);
bool is_btcpp_reserved_attribute(std::string_view name);
// Names of the nodes BT.CPP 4's BehaviorTreeFactory registers itself (a leaf ID must not be one).
const std::vector<std::string>& btcpp_builtin_node_ids();

}  // namespace btforge::bt
