// BehaviorTree.CPP is not packaged for Debian, so this test checks exported XML against the
// rules BT.CPP 4's loader applies, read from its sources (github.com/BehaviorTree/BehaviorTree.CPP):
//  - src/xml_parsing.cpp, XMLParser::PImpl::loadDocImpl and VerifyXML():
//    the document parses; the root element is <root>; BTCPP_format is present (else a warning);
//    at most one <TreeNodesModel>; every <Action>/<Condition>/<Control>/... in it has an ID;
//    every <BehaviorTree> has exactly one child and an ID that is not a registered node; every
//    node element is a registered node (built-in control or a user ID) -- a control node has
//    >= 1 child, an action or condition none; main_tree_to_execute names a BehaviorTree.
//  - src/xml_parsing.cpp, createNodeFromXML(): a compact element (<Place .../>) must not carry
//    an ID attribute; every attribute that IsAllowedPortName() must be a port of the node's
//    manifest ("a port with name [..] is found in the XML but not in the providedPorts()").
//  - src/basic_types.cpp, IsAllowedPortName()/IsReservedAttribute(), and
//    docs/name_validation_rules.md (findForbiddenChar): IDs non-empty, not "Root", without
//    whitespace < > & " ' / \ : * ? | . or control characters; port names start with a letter,
//    are not name/ID/_autoremap/_skipIf/..., and have no forbidden characters.
//  - src/controls/parallel_node.cpp: success_count/failure_count are integers; the node throws
//    when there are fewer children than either threshold (negative values count from the end).
//  - src/bt_factory.cpp: the built-in IDs (a user node registered under one would clash).
// Here the "registered nodes" are BT.CPP's built-ins plus exactly what <TreeNodesModel>
// declares, which is what a program that registers the model's nodes would have.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>

#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

struct DeclaredNode {
  std::string type;  // "Action" or "Condition"
  std::set<std::string> ports;
};

std::size_t children_of(const tinyxml2::XMLElement* e) {
  std::size_t n = 0;
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) ++n;
  return n;
}

long signed_threshold(long value, std::size_t children) {
  return value < 0 ? static_cast<long>(children) + value + 1 : value;
}

// Every violation of the loader's rules, as readable lines; empty when BT.CPP would load it.
std::vector<std::string> btcpp_loader_violations(const std::string& xml) {
  std::vector<std::string> problems;
  auto problem = [&](const tinyxml2::XMLElement* e, const std::string& text) {
    problems.push_back("line " + std::to_string(e ? e->GetLineNum() : 0) + ": " + text);
  };
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return {"XML does not parse"};
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "root") return {"the root element is not <root>"};
  if (!root->Attribute("BTCPP_format", "4")) problem(root, "BTCPP_format is not \"4\"");

  const auto* model = root->FirstChildElement("TreeNodesModel");
  if (!model)
    problem(root, "no <TreeNodesModel>");
  else if (model->NextSiblingElement("TreeNodesModel"))
    problem(model, "more than one <TreeNodesModel>");

  std::map<std::string, DeclaredNode> declared;
  for (auto* m = model ? model->FirstChildElement() : nullptr; m; m = m->NextSiblingElement()) {
    const std::string type = m->Name();
    const char* id = m->Attribute("ID");
    if (type != "Action" && type != "Condition") problem(m, "model entry <" + type + "> is not an Action or Condition");
    if (!id) {
      problem(m, "model entry without ID");
      continue;
    }
    if (!is_valid_btcpp_id(id)) problem(m, std::string("ID '") + id + "' has a forbidden character or is reserved");
    const auto& builtins = btcpp_builtin_node_ids();
    if (std::find(builtins.begin(), builtins.end(), id) != builtins.end())
      problem(m, std::string("ID '") + id + "' is a BT.CPP built-in");
    if (declared.count(id)) problem(m, std::string("ID '") + id + "' declared twice");
    DeclaredNode& node = declared[id];
    node.type = type;
    for (auto* p = m->FirstChildElement(); p; p = p->NextSiblingElement()) {
      const char* port = p->Attribute("name");
      if (std::string(p->Name()) != "input_port") problem(p, "port element is not <input_port>");
      if (!port) {
        problem(p, "port without name");
        continue;
      }
      if (!is_valid_btcpp_port_name(port)) problem(p, std::string("port name '") + port + "' is not allowed by BT.CPP");
      if (!node.ports.insert(port).second) problem(p, std::string("port '") + port + "' declared twice");
    }
  }

  std::vector<const tinyxml2::XMLElement*> trees;
  for (auto* t = root->FirstChildElement("BehaviorTree"); t; t = t->NextSiblingElement("BehaviorTree"))
    trees.push_back(t);
  if (trees.size() != 1) problem(root, "expected exactly one <BehaviorTree>");
  const char* main = root->Attribute("main_tree_to_execute");
  if (!main) problem(root, "no main_tree_to_execute");
  for (const auto* t : trees) {
    const char* id = t->Attribute("ID");
    if (!id)
      problem(t, "<BehaviorTree> without ID");
    else {
      if (main && std::string(id) != main) problem(t, "main_tree_to_execute does not name this tree");
      if (declared.count(id)) problem(t, "the tree ID is a registered node");
      const auto& builtins = btcpp_builtin_node_ids();
      if (std::find(builtins.begin(), builtins.end(), id) != builtins.end())
        problem(t, "the tree ID is a built-in node");
    }
    if (children_of(t) != 1) problem(t, "<BehaviorTree> must have exactly 1 child");
  }

  static const std::set<std::string> controls = {"ReactiveSequence", "ReactiveFallback", "Sequence", "Fallback",
                                                 "Parallel"};
  std::set<std::string> used_ids;
  std::function<void(const tinyxml2::XMLElement*)> check = [&](const tinyxml2::XMLElement* e) {
    const std::string name = e->Name();
    if (e->Attribute("ID")) problem(e, "compact element <" + name + "> carries an ID attribute");
    if (controls.count(name)) {
      if (children_of(e) == 0) problem(e, "control node without children");
      if (name == "Parallel") {
        const std::size_t n = children_of(e);
        const long s = e->IntAttribute("success_count", 0);
        const long f = e->IntAttribute("failure_count", 0);
        if (!e->Attribute("success_count") || !e->Attribute("failure_count"))
          problem(e, "Parallel without explicit thresholds");
        int parsed = 0;
        if (e->QueryIntAttribute("success_count", &parsed) != tinyxml2::XML_SUCCESS ||
            e->QueryIntAttribute("failure_count", &parsed) != tinyxml2::XML_SUCCESS)
          problem(e, "success_count or failure_count is not an integer");
        const long sm = signed_threshold(s, n), fm = signed_threshold(f, n);
        if (sm < 1 || static_cast<std::size_t>(sm) > n) problem(e, "Parallel can never succeed (success_count)");
        if (fm < 1 || static_cast<std::size_t>(fm) > n) problem(e, "Parallel can never fail (failure_count)");
        // Our semantics: fails when more than N-M fail.
        if (fm != static_cast<long>(n) - sm + 1) problem(e, "failure_count is not N-M+1");
      }
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string attr = a->Name();
        if (attr != "success_count" && attr != "failure_count" && attr != "_uid" && attr != "name")
          problem(e, "unexpected attribute " + attr + " on a control node");
      }
      for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) check(c);
      return;
    }
    auto it = declared.find(name);
    if (it == declared.end()) {
      problem(e, "Node not recognized: " + name + " (not declared in <TreeNodesModel>)");
      return;
    }
    used_ids.insert(name);
    if (children_of(e) != 0) problem(e, "leaf with children");
    if (!e->Attribute("name")) problem(e, "leaf without name attribute");
    std::set<std::string> given;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string attr = a->Name();
      if (!is_valid_btcpp_port_name(attr)) {
        // Not a port: must be a reserved attribute BT.CPP knows, or metadata it ignores.
        if (attr != "name" && attr != "_uid") problem(e, "attribute " + attr + " is neither a port nor name");
        continue;
      }
      if (!it->second.ports.count(attr)) problem(e, "port " + attr + " not in the model of " + name);
      given.insert(attr);
    }
    if (given != it->second.ports) problem(e, "leaf " + name + " does not set every port of its model");
  };
  for (const auto* t : trees)
    if (auto* first = t->FirstChildElement()) check(first);
  for (const auto& [id, node] : declared)
    if (!used_ids.count(id)) problems.push_back("model declares unused ID " + id);
  return problems;
}

TEST(XmlBtcppRules, TheCheckerCatchesBrokenFiles) {
  // The checker itself must fail on files BT.CPP rejects, or it proves nothing.
  const char* broken[] = {
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Place name=\"p\" x=\"a\"/></BehaviorTree></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Place ID=\"Place\" "
      "name=\"p\"/></BehaviorTree>"
      "<TreeNodesModel><Action ID=\"Place\"/></TreeNodesModel></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Place name=\"p\" "
      "name_=\"a\"/></BehaviorTree>"
      "<TreeNodesModel><Action ID=\"Place\"><input_port name=\"x\"/></Action></TreeNodesModel></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Parallel success_count=\"3\" "
      "failure_count=\"1\">"
      "<Wait name=\"w\"/></Parallel></BehaviorTree><TreeNodesModel><Action ID=\"Wait\"/></TreeNodesModel></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Sequence/></BehaviorTree>"
      "<TreeNodesModel/></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><A.b name=\"w\"/></BehaviorTree>"
      "<TreeNodesModel><Action ID=\"A.b\"/></TreeNodesModel></root>",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Wait name=\"w\" "
      "name2=\"x\"/></BehaviorTree>"
      "<TreeNodesModel><Action ID=\"Wait\"><input_port name=\"name\"/><input_port "
      "name=\"name2\"/></Action></TreeNodesModel></root>",
  };
  for (const char* xml : broken) EXPECT_FALSE(btcpp_loader_violations(xml).empty()) << xml;
  const char* good =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Wait name=\"wait\"/></BehaviorTree>"
      "<TreeNodesModel><Action ID=\"Wait\"/></TreeNodesModel></root>";
  EXPECT_TRUE(btcpp_loader_violations(good).empty());
}

TEST(XmlBtcppRules, ExportedTreesPassTheLoaderRules) {
  const Vocabulary v = testing::make_test_vocabulary();
  std::mt19937_64 rng(20240601);
  for (int k = 0; k < 1500; ++k) {
    const Tree t = testing::random_tree(rng, v);
    XmlOptions options;
    options.node_uids = k % 2 == 1;
    if (k % 5 == 0) options.tree_id = "On";  // collides with a leaf ID; leaves must move aside
    const std::string xml = to_btcpp_xml(t, v, options);
    const auto problems = btcpp_loader_violations(xml);
    ASSERT_TRUE(problems.empty()) << problems.front() << "\n" << xml;
  }
}

TEST(XmlBtcppRules, EveryVocabularyLeafGetsALegalIdAndPorts) {
  const Vocabulary v = testing::make_test_vocabulary();
  const BtcppNames names(v, "MainTree");
  std::set<std::pair<std::string, int>> id_kinds;
  for (const auto& m : names.models()) {
    EXPECT_TRUE(is_valid_btcpp_id(m.id)) << m.id;
    EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(m.id[0]))) << m.id;  // an XML element name
    for (const auto& p : m.ports) EXPECT_TRUE(is_valid_btcpp_port_name(p)) << m.id << "." << p;
    EXPECT_TRUE(id_kinds.insert({m.id, 0}).second) << "duplicate ID " << m.id;
  }
}

}  // namespace
}  // namespace btforge::bt
