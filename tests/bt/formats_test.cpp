// XML, JSON, DOT, text view and tree_file: exact output on small trees and import errors.
#include <gtest/gtest.h>

#include "btforge/bt/dot.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/text_view.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_test_vocabulary;

Tree genome(const std::string& text, const Vocabulary& v) {
  GenomeParse p = parse_genome(text, v);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.errors[0].message);
  return p.tree;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// ---------------------------------------------------------------------------------------- XML

TEST(Xml, ExportsTheDesignedLayout) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome(
      "s( f( on(a,b) sm( holding(a) place(a,b) ) ) p2( hand_empty wait clear(c) ) fm( wait ) p( wait wait ) )", v);
  const std::string xml = to_btcpp_xml(t, v);
  EXPECT_TRUE(contains(xml, "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">")) << xml;
  EXPECT_TRUE(contains(xml, "<BehaviorTree ID=\"MainTree\">"));
  EXPECT_TRUE(contains(xml, "<ReactiveSequence>"));
  EXPECT_TRUE(contains(xml, "<ReactiveFallback>"));
  EXPECT_TRUE(contains(xml, "<Sequence>"));
  EXPECT_TRUE(contains(xml, "<Fallback>"));
  EXPECT_TRUE(contains(xml, "<Parallel success_count=\"2\" failure_count=\"2\">"));
  EXPECT_TRUE(contains(xml, "<Parallel success_count=\"-1\" failure_count=\"1\">"));
  EXPECT_TRUE(contains(xml, "<On name=\"on(a,b)\" x=\"a\" s=\"b\"/>"));
  EXPECT_TRUE(contains(xml, "<Place name=\"place(a,b)\" x=\"a\" s=\"b\"/>"));
  EXPECT_TRUE(contains(xml, "<HandEmpty name=\"hand_empty\"/>"));
  EXPECT_TRUE(contains(xml, "<Condition ID=\"On\">"));
  EXPECT_TRUE(contains(xml, "<input_port name=\"x\" type=\"std::string\"/>"));
  EXPECT_TRUE(contains(xml, "<Action ID=\"Place\">"));
  EXPECT_TRUE(contains(xml, "<Action ID=\"Wait\"/>"));
  // TreeNodesModel after the tree, declared once per ID.
  EXPECT_LT(xml.find("<BehaviorTree"), xml.find("<TreeNodesModel>"));
  EXPECT_EQ(xml.find("<Action ID=\"Wait\""), xml.rfind("<Action ID=\"Wait\""));
}

TEST(Xml, IdsAndPortsAvoidWhatBtcppReserves) {
  const Vocabulary v = make_test_vocabulary();
  const BtcppNames names(v, "MainTree");
  auto id_of = [&](const std::string& leaf) { return names.id(*v.find(leaf)); };
  auto ports_of = [&](const std::string& leaf) { return names.ports(*v.find(leaf)); };
  EXPECT_EQ(id_of("hand_empty"), "HandEmpty");
  EXPECT_EQ(id_of("handEmpty"), "HandEmpty_2");   // CamelCases to the same ID
  EXPECT_EQ(id_of("sequence(a)"), "Sequence_2");  // "Sequence" is BT.CPP's
  EXPECT_EQ(ports_of("sequence(a)"), (std::vector<std::string>{"name_"}));
  EXPECT_EQ(id_of("at.spot-1(a,b)"), "AtSpot1");  // '.' is forbidden
  EXPECT_EQ(ports_of("at.spot-1(a,b)"), (std::vector<std::string>{"p1st", "ID_"}));
  EXPECT_EQ(id_of("Pick(a)"), "Pick");
  EXPECT_EQ(id_of("pick(a,b)"), "Pick_2");            // action vs condition with the same ID
  EXPECT_EQ(id_of("on(a,b)"), id_of("on(c,table)"));  // one ID per head
  EXPECT_EQ(ports_of("move_to(a,b)"), (std::vector<std::string>{"from", "from_"}));
  // The tree ID is taken too.
  const BtcppNames named(v, "On");
  EXPECT_EQ(named.id(*v.find("on(a,b)")), "On_2");
}

TEST(Xml, ValidationHelpersFollowBtcpp) {
  EXPECT_TRUE(is_valid_btcpp_id("Place"));
  EXPECT_TRUE(is_valid_btcpp_id("My-Action_2"));
  EXPECT_FALSE(is_valid_btcpp_id(""));
  EXPECT_FALSE(is_valid_btcpp_id("Root"));
  EXPECT_FALSE(is_valid_btcpp_id("My Action"));
  EXPECT_FALSE(is_valid_btcpp_id("a.b"));
  EXPECT_FALSE(is_valid_btcpp_id("a/b"));
  EXPECT_FALSE(is_valid_btcpp_id("a<b"));
  EXPECT_TRUE(is_valid_btcpp_port_name("x"));
  EXPECT_FALSE(is_valid_btcpp_port_name("name"));
  EXPECT_FALSE(is_valid_btcpp_port_name("ID"));
  EXPECT_FALSE(is_valid_btcpp_port_name("_skipIf"));
  EXPECT_FALSE(is_valid_btcpp_port_name("1st"));
  EXPECT_FALSE(is_valid_btcpp_port_name("a.b"));
}

TEST(Xml, NodeUidsArePreorderFromOne) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( hand_empty f( wait ) )", v);
  XmlOptions options;
  options.node_uids = true;
  const std::string xml = to_btcpp_xml(t, v, options);
  EXPECT_TRUE(contains(xml, "<ReactiveSequence _uid=\"1\">")) << xml;
  EXPECT_TRUE(contains(xml, "<HandEmpty name=\"hand_empty\" _uid=\"2\"/>")) << xml;
  EXPECT_TRUE(contains(xml, "<ReactiveFallback _uid=\"3\">"));
  EXPECT_TRUE(contains(xml, "<Wait name=\"wait\" _uid=\"4\"/>"));
  const TreeParse back = parse_btcpp_xml(xml, v);
  ASSERT_TRUE(back.ok()) << back.error->message;
  EXPECT_EQ(back.tree, t);
}

TEST(Xml, ImportsHandWrittenBtcppFiles) {
  const Vocabulary v = make_test_vocabulary();
  // Explicit forms, no names (ID + ports), BT.CPP's Parallel defaults, a second tree. The ID and
  // the ports decide which leaf an element is; a name must agree with them (a name that
  // names another leaf, or none such as "renamed in Groot", is an error,
  // tests/bt/format_limits_test.cpp).
  const char* xml = R"XML(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="Main">
    <Control ID="ReactiveSequence">
      <Condition ID="On" x="a" s="b"/>
      <Action ID="Pick_2" name="pick(a,c)" x="a" s="c"/>
      <Parallel>
        <Wait/>
        <Place x="a" s="table"/>
      </Parallel>
      <HandEmpty/>
    </Control>
  </BehaviorTree>
</root>)XML";
  const TreeParse p = parse_btcpp_xml(xml, v);
  ASSERT_TRUE(p.ok()) << p.error->line << ": " << p.error->message;
  EXPECT_EQ(to_genome(p.tree, v), "s( on(a,b) pick(a,c) p( wait place(a,table) ) hand_empty )");
}

TEST(Xml, ImportErrorsCarryTheLine) {
  const Vocabulary v = make_test_vocabulary();
  struct Case {
    const char* xml;
    std::size_t line;
    const char* message_part;
  };
  const Case cases[] = {
      {"", 0, "XML syntax"},
      {"<root>\n<BehaviorTree>\n</root>", 2, "XML syntax"},  // tinyxml2 names the unclosed element
      {"<tree/>", 1, "must be <root>"},
      {"<root BTCPP_format=\"3\"><BehaviorTree><Wait/></BehaviorTree></root>", 1, "only version 4"},
      {"<root>\n</root>", 1, "exactly one <BehaviorTree>"},
      {"<root main_tree_to_execute=\"X\">\n<BehaviorTree ID=\"Y\"><Wait/></BehaviorTree></root>", 1,
       "names no <BehaviorTree>"},
      {"<root>\n<BehaviorTree>\n<Wait/><Wait/></BehaviorTree></root>", 2, "exactly 1 child"},
      {"<root>\n<BehaviorTree>\n<ReactiveSequence>\n<Wait/>\n<Fly/>\n</ReactiveSequence></BehaviorTree></root>", 5,
       "unknown node <Fly>"},
      {"<root>\n<BehaviorTree>\n<Sequence/>\n</BehaviorTree></root>", 3, "1 or more children"},
      {"<root>\n<BehaviorTree>\n<Inverter><Wait/></Inverter></BehaviorTree></root>", 3, "no btforge equivalent"},
      {"<root>\n<BehaviorTree>\n<Parallel success_count=\"2\" "
       "failure_count=\"1\">\n<Wait/><Wait/><Wait/></Parallel></BehaviorTree></root>",
       3, "failure_count=2"},
      {"<root>\n<BehaviorTree>\n<Parallel success_count=\"4\">\n<Wait/><Wait/></Parallel></BehaviorTree></root>", 3,
       "not in 1..2"},
      {"<root>\n<BehaviorTree>\n<Parallel success_count=\"two\"><Wait/></Parallel></BehaviorTree></root>", 3,
       "not an integer"},
      {"<root>\n<BehaviorTree>\n<On x=\"a\"/></BehaviorTree></root>", 3, "misses the port 's'"},
      {"<root>\n<BehaviorTree>\n<On x=\"a\" s=\"a\"/></BehaviorTree></root>", 3, "unknown leaf 'on(a,a)'"},
      {"<root>\n<BehaviorTree>\n<Condition ID=\"Wait\"/></BehaviorTree></root>", 3, "is an action, not a condition"},
      {"<root>\n<BehaviorTree>\n<Action name=\"wait\"/></BehaviorTree></root>", 3, "must have the attribute ID"},
      {"<root>\n<BehaviorTree>\n<Wait ID=\"Wait\"/></BehaviorTree></root>", 3, "ID is not allowed"},
      {"<root>\n<BehaviorTree>\n<Wait><Wait/></Wait></BehaviorTree></root>", 3, "must not have children"},
      {"<root><BehaviorTree><Wait/></BehaviorTree>\n<TreeNodesModel/>\n<TreeNodesModel/></root>", 3,
       "single <TreeNodesModel>"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.xml);
    const TreeParse p = parse_btcpp_xml(c.xml, v);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error->line, c.line) << p.error->message;
    EXPECT_TRUE(contains(p.error->message, c.message_part)) << p.error->message;
    EXPECT_TRUE(p.tree.empty());
  }
}

// The errors tinyxml2 gives a line only (nesting too deep) and the checks of the root's attributes
// and trees carry a column as every other XML error does: of the offending element or attribute.
TEST(Xml, RootAndNestingErrorsCarryTheColumn) {
  const Vocabulary v = make_test_vocabulary();
  struct Case {
    std::string xml;
    std::size_t line, column;
    const char* message_part;
  };
  std::string deep = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">\n";
  for (int k = 0; k < 120; ++k) deep += "<Sequence>\n";
  // All on one line: the element 99 deep is the 97th <Sequence>, after <root> and <BehaviorTree>.
  std::string flat = "<root><BehaviorTree>";
  for (int k = 0; k < 120; ++k) flat += "<Sequence>";
  const Case cases[] = {
      {"<tree/>", 1, 1, "must be <root>"},
      {"<root BTCPP_format=\"3\"><BehaviorTree><Wait/></BehaviorTree></root>", 1, 7, "only version 4"},
      {"<root>\n  <BehaviorTree ID=\"A\"><Wait/></BehaviorTree>\n  <BehaviorTree "
       "ID=\"B\"><Wait/></BehaviorTree>\n</root>",
       3, 3, "it holds 2"},
      {"<root>\n</root>", 1, 1, "it holds 0"},
      {"<root BTCPP_format=\"4\" main_tree_to_execute=\"X\">\n<BehaviorTree ID=\"Y\"><Wait/></BehaviorTree></root>", 1,
       24, "names no <BehaviorTree>"},
      {"<root>\n  <BehaviorTree>\n<Wait/><Wait/></BehaviorTree></root>", 2, 3, "exactly 1 child"},
      {"<root><BehaviorTree><Wait/></BehaviorTree>\n<TreeNodesModel/>\n  <TreeNodesModel/></root>", 3, 3,
       "single <TreeNodesModel>"},
      {deep, 98, 1, "too deep"},
      {flat, 1, 21 + 10 * 96, "too deep"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.xml.substr(0, 120));
    const TreeParse p = parse_btcpp_xml(c.xml, v);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error->line, c.line) << p.error->message;
    EXPECT_EQ(p.error->column, c.column) << p.error->message;
    EXPECT_TRUE(contains(p.error->message, c.message_part)) << p.error->message;
  }
}

// A hand-edited file that leaves an element open gets tinyxml2's error in plain words, at the
// element's line and column, not its internal error code.
TEST(Xml, SyntaxErrorsNameTheElementAndColumn) {
  const Vocabulary v = make_test_vocabulary();
  const char* xml =
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n"
      "      <Wait>\n    </Sequence>\n  </BehaviorTree>\n</root>";
  const TreeParse p = parse_btcpp_xml(xml, v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->line, 4u);
  EXPECT_EQ(p.error->column, 7u);
  EXPECT_TRUE(contains(p.error->message, "<Wait>")) << p.error->message;
  EXPECT_FALSE(contains(p.error->message, "ErrorID")) << p.error->message;
  EXPECT_FALSE(contains(p.error->message, "XML_ERROR")) << p.error->message;
}

// --------------------------------------------------------------------------------------- JSON

TEST(Json, ExportsTheDocumentedSchema) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( on(a,b) p2( wait hand_empty wait ) p( wait ) sm( wait ) fm( wait ) f( wait ) )", v);
  const nlohmann::json j = to_json(t, v);
  EXPECT_EQ(j["type"], "sequence");
  EXPECT_EQ(j["children"][0], (nlohmann::json{{"type", "condition"}, {"name", "on(a,b)"}}));
  EXPECT_EQ(j["children"][1]["type"], "parallel");
  EXPECT_EQ(j["children"][1]["threshold"], 2);
  EXPECT_EQ(j["children"][1]["children"][0], (nlohmann::json{{"type", "action"}, {"name", "wait"}}));
  EXPECT_FALSE(j["children"][2].contains("threshold"));  // `p(`: all children
  EXPECT_EQ(j["children"][3]["type"], "sequence_memory");
  EXPECT_EQ(j["children"][4]["type"], "fallback_memory");
  EXPECT_EQ(j["children"][5]["type"], "fallback");
  const std::string text = to_json_text(t, v);
  EXPECT_EQ(text.back(), '\n');
  const TreeParse back = parse_json_tree(text, v);
  ASSERT_TRUE(back.ok()) << back.error->message;
  EXPECT_EQ(back.tree, t);
}

// From text every error points at its line and column (a schema error at the offending value, or
// at the key when the key is wrong); from a parsed document a schema error names its JSON pointer.
TEST(Json, ImportErrorsNameThePlace) {
  const Vocabulary v = make_test_vocabulary();
  struct Case {
    const char* json;
    std::size_t line, column;
    const char* pointer;  // nullptr for a syntax error (no document)
    const char* message_part;
  };
  const Case cases[] = {
      {"{\"type\": \"sequence\",\n \"children\": [ }", 2, 16, nullptr, "JSON syntax"},
      {"[]", 1, 1, "/", "a node must be an object"},
      {"{}", 1, 1, "/", "missing \"type\""},
      {"{\"type\": 3}", 1, 10, "/type", "\"type\" must be a string"},
      {"{\"type\": \"loop\"}", 1, 10, "/type", "unknown type 'loop'"},
      {"{\"type\": \"sequence\"}", 1, 1, "/", "needs \"children\""},
      {"{\"type\": \"sequence\", \"children\": []}", 1, 34, "/children", "at least one child"},
      {"{\"type\": \"sequence\", \"children\": {}}", 1, 34, "/children", "must be an array"},
      {"{\"type\": \"sequence\", \"children\": [{\"type\": \"action\", \"name\": \"fly\"}]}", 1, 62, "/children/0/name",
       "unknown leaf 'fly'"},
      {"{\"type\": \"sequence\", \"children\": [{\"type\": \"condition\", \"name\": \"wait\"}]}", 1, 44,
       "/children/0/type", "'wait' is an action, not a condition"},
      {"{\"type\": \"action\"}", 1, 1, "/", "needs a \"name\""},
      {"{\"type\": \"action\", \"name\": 1}", 1, 28, "/name", "\"name\" must be a string"},
      {"{\"type\": \"action\", \"name\": \"wait\", \"children\": []}", 1, 36, "/children", "unexpected key"},
      {"{\"type\": \"sequence\", \"threshold\": 1, \"children\": [{\"type\": \"action\", \"name\": \"wait\"}]}", 1, 22,
       "/threshold", "unexpected key 'threshold'"},
      {"{\"type\": \"parallel\", \"threshold\": 2, \"children\": [{\"type\": \"action\", \"name\": \"wait\"}]}", 1, 35,
       "/threshold", "threshold 2 not in 1..1"},
      {"{\"type\": \"parallel\", \"threshold\": 1.5, \"children\": [{\"type\": \"action\", \"name\": \"wait\"}]}", 1,
       35, "/threshold", "must be an integer"},
      // Spread over lines, a repeated key (the last one counts, as the parser keeps it) and an
      // escaped key name.
      {"{\"type\": \"sequence\",\n \"children\": [\n  {\"type\": \"action\", \"name\": \"wait\"},\n"
       "  {\"type\": \"action\", \"name\": \"wait\", \"\\u006eame\": \"fly\"}]}",
       4, 51, "/children/1/name", "unknown leaf 'fly'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.json);
    const TreeParse p = parse_json_tree(c.json, v);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error->line, c.line) << p.error->message;
    EXPECT_EQ(p.error->column, c.column) << p.error->message;
    EXPECT_TRUE(contains(p.error->message, c.message_part)) << p.error->message;
    if (c.pointer == nullptr) continue;
    const TreeParse d = tree_from_json(nlohmann::json::parse(c.json), v);
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error->line, 0U);
    EXPECT_TRUE(contains(d.error->message, std::string(c.pointer) + ": ")) << d.error->message;
    EXPECT_TRUE(contains(d.error->message, c.message_part)) << d.error->message;
  }
}

// ---------------------------------------------------------------------------------------- DOT

TEST(Dot, DrawsPyTreesShapesInOrder) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( f( on(a,b) wait ) p2( wait wait wait ) sm( wait ) fm( wait ) p( wait ) )", v);
  const std::string dot = to_dot(t, v);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u);
  EXPECT_TRUE(contains(dot, "ordering=\"out\""));
  EXPECT_TRUE(contains(dot, "n0 [label=\"→\", shape=box, fillcolor=orange]")) << dot;
  EXPECT_TRUE(contains(dot, "n1 [label=\"?\", shape=octagon, fillcolor=cyan]"));
  EXPECT_TRUE(contains(dot, "n2 [label=\"on(a,b)\", shape=ellipse"));
  EXPECT_TRUE(contains(dot, "n3 [label=\"wait\", shape=box"));
  EXPECT_TRUE(contains(dot, "n4 [label=\"⇉ 2/3\", shape=parallelogram, fillcolor=gold]"));
  EXPECT_TRUE(contains(dot, "n8 [label=\"→*\", shape=box, fillcolor=orange, peripheries=2]"));
  EXPECT_TRUE(contains(dot, "n10 [label=\"?*\", shape=octagon, fillcolor=cyan, peripheries=2]"));
  EXPECT_TRUE(contains(dot, "[label=\"⇉ 1/1\""));
  EXPECT_TRUE(contains(dot, "n0 -> n1;\n  n0 -> n4;\n  n0 -> n8;"));
  EXPECT_FALSE(contains(dot, "penwidth"));
}

TEST(Dot, ColoursNodesByStatus) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("f( on(a,b) wait hand_empty )", v);
  const std::vector<Status> status = {Status::Running, Status::Failure, Status::Running, Status::Idle};
  const std::string dot = to_dot(t, v, status);
  EXPECT_TRUE(contains(dot, "n0 [label=\"?\", shape=octagon, fillcolor=cyan, color=blue, penwidth=3]")) << dot;
  EXPECT_TRUE(contains(dot, "n1 [label=\"on(a,b)\", shape=ellipse, fillcolor=lightgoldenrod1, color=red, penwidth=3]"));
  EXPECT_TRUE(contains(
      dot, "n2 [label=\"wait\", shape=box, fillcolor=gray90, style=\"filled,rounded\", color=blue, penwidth=3]"));
  EXPECT_TRUE(contains(dot, "n3 [label=\"hand_empty\", shape=ellipse, fillcolor=lightgoldenrod1];"));
  const std::string success = to_dot(Tree::make_leaf(*v.find("wait")), v, {Status::Success});
  EXPECT_TRUE(contains(success, "color=green"));
}

TEST(Dot, EscapesQuotesInNames) {
  Vocabulary v;
  v.add_action(testing::make_leaf_info("say\"hi\\", {}, {}));
  const std::string dot = to_dot(Tree::make_leaf(Node::action(0)), v);
  EXPECT_TRUE(contains(dot, "label=\"say\\\"hi\\\\\"")) << dot;
}

// ---------------------------------------------------------------------------------- text view

TEST(TextView, IndentsOneNodePerLine) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( f( on(a,b) place(a,b) ) p2( wait wait wait ) p( wait ) sm( wait ) fm( wait ) )", v);
  EXPECT_EQ(to_text_view(t, v),
            "Sequence\n"
            "  Fallback\n"
            "    condition on(a,b)\n"
            "    action place(a,b)\n"
            "  Parallel (2 of 3)\n"
            "    action wait\n"
            "    action wait\n"
            "    action wait\n"
            "  Parallel (all 1)\n"
            "    action wait\n"
            "  Sequence (memory)\n"
            "    action wait\n"
            "  Fallback (memory)\n"
            "    action wait\n");
}

TEST(TextView, MarksStatuses) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("f( on(a,b) wait hand_empty )", v);
  EXPECT_EQ(to_text_view(t, v, {Status::Running, Status::Failure, Status::Running, Status::Idle}),
            "[~] Fallback\n"
            "[-]   condition on(a,b)\n"
            "[~]   action wait\n"
            "[ ]   condition hand_empty\n");
  EXPECT_EQ(to_text_view(Tree::make_leaf(*v.find("wait")), v, {Status::Success}), "[+] action wait\n");
}

// ---------------------------------------------------------------------------------- tree file

TEST(TreeFile, TellsFormatsApartByContent) {
  EXPECT_EQ(detect_tree_format("  \n<root/>"), TreeFormat::Xml);
  EXPECT_EQ(detect_tree_format("\xEF\xBB\xBF<root/>"), TreeFormat::Xml);
  EXPECT_EQ(detect_tree_format("\t{\"type\": 1}"), TreeFormat::Json);
  EXPECT_EQ(detect_tree_format("s( wait )"), TreeFormat::Genome);
  EXPECT_EQ(detect_tree_format(""), TreeFormat::Genome);
}

TEST(TreeFile, LoadsEveryInputFormatToTheSameTree) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( f( on(a,b) sm( holding(a) place(a,b) ) ) p2( wait hand_empty ) )", v);
  for (TreeFormat format : {TreeFormat::Genome, TreeFormat::Json, TreeFormat::Xml}) {
    SCOPED_TRACE(std::string(tree_format_name(format)));
    const std::string text = format_tree(t, v, format);
    const TreeParse p = load_tree_text(text, v);
    ASSERT_TRUE(p.ok()) << p.error->message;
    EXPECT_EQ(p.tree, t);
  }
}

TEST(TreeFile, FormatsByName) {
  const Vocabulary v = make_test_vocabulary();
  const Tree t = genome("s( wait )", v);
  EXPECT_EQ(*format_tree(t, v, "genome"), "s( wait )\n");
  EXPECT_EQ(*format_tree(t, v, "text"), "Sequence\n  action wait\n");
  EXPECT_TRUE(contains(*format_tree(t, v, "dot"), "digraph"));
  EXPECT_TRUE(contains(*format_tree(t, v, "xml"), "BTCPP_format=\"4\""));
  EXPECT_TRUE(contains(*format_tree(t, v, "json"), "\"sequence\""));
  EXPECT_FALSE(format_tree(t, v, "png").has_value());
  for (const char* name : {"text", "genome", "json", "dot", "xml"})
    EXPECT_EQ(tree_format_name(*tree_format_from_name(name)), name);
}

TEST(TreeFile, GenomeErrorsGetLineAndColumn) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse p = load_tree_text("s(\n  wait\n  fly(a)\n)\n", v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->line, 3u);
  EXPECT_EQ(p.error->column, 3u);
  EXPECT_TRUE(contains(p.error->message, "genome token 3: unknown leaf 'fly(a)'")) << p.error->message;
  const TreeParse missing = load_tree_text("s(\n  wait\n", v);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error->line, 3u);
  EXPECT_EQ(missing.error->column, 1u);
}

TEST(TreeFile, XmlAndJsonErrorsKeepTheirLines) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse xml = load_tree_text("\n<root>\n<BehaviorTree>\n<Fly/>\n</BehaviorTree>\n</root>\n", v);
  ASSERT_FALSE(xml.ok());
  EXPECT_EQ(xml.error->line, 4u);
  const TreeParse json = load_tree_text("{\n\"type\": \"sequence\",\n\"children\": [\n}", v);
  ASSERT_FALSE(json.ok());
  EXPECT_EQ(json.error->line, 4u);
  EXPECT_EQ(json.error->column, 1u);
}

}  // namespace
}  // namespace btforge::bt

namespace btforge::bt {
namespace {

TEST(Json, ErrorsSayAnActionNode) {
  const Vocabulary v = testing::make_test_vocabulary();
  const TreeParse p = parse_json_tree(R"({"type": "action", "name": "wait", "children": []})", v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->message, "unexpected key 'children' in an action node");
}

}  // namespace
}  // namespace btforge::bt
