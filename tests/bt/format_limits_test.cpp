// What btforge writes must read back: XML is written only as deep as
// tinyxml2 reads it, every format refuses what its reader would refuse, a .btlog refuses trees
// whose node ids would wrap, an XML leaf is the leaf its ID and ports say (a contradicting name
// is an error with line and column), and genome errors stop at the first bad token and echo it
// cut and escaped.
#include <gtest/gtest.h>

#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/trace.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_leaf_info;

Vocabulary vocabulary() {
  Vocabulary v;
  v.add_condition(make_leaf_info("hand_empty", {}, {}));
  v.add_condition(make_leaf_info("on", {"a", "b"}, {"x", "y"}));
  v.add_condition(make_leaf_info("on", {"b", "a"}, {"x", "y"}));
  v.add_action(make_leaf_info("pick", {"red", "table"}, {"x", "s"}));
  return v;
}

Tree nested(std::size_t depth, const Vocabulary& v) {
  std::string g;
  for (std::size_t i = 1; i < depth; ++i) g += "s( ";
  g += "hand_empty ";
  for (std::size_t i = 1; i < depth; ++i) g += ") ";
  GenomeParse p = parse_genome(g, v);
  EXPECT_TRUE(p.ok());
  return p.tree;
}

TEST(FormatLimits, XmlAtItsLimitReadsBackAndOneDeeperIsRefusedByTheWriter) {
  const Vocabulary v = vocabulary();
  const Tree at_limit = nested(kMaxXmlTreeDepth, v);
  const auto xml = format_tree(at_limit, v, "xml");
  ASSERT_TRUE(xml);
  const TreeParse back = load_tree_text(*xml, v);
  ASSERT_TRUE(back.ok()) << back.error->message;
  EXPECT_EQ(back.tree, at_limit);

  const Tree deeper = nested(kMaxXmlTreeDepth + 1, v);
  std::string problem;
  EXPECT_FALSE(format_tree(deeper, v, "xml", &problem));
  EXPECT_NE(problem.find("is read back only up to 97 levels"), std::string::npos) << problem;
  // What the writer would have produced does not read back either: the limits agree.
  EXPECT_FALSE(load_tree_text(to_btcpp_xml(deeper, v), v).ok());
  // genome and json hold it.
  EXPECT_TRUE(format_tree(deeper, v, "genome"));
  EXPECT_TRUE(format_tree(deeper, v, "json"));
}

// A deep tree with many nodes (like the planner's tree of IPC driverlog p20, 46,176 nodes 192
// levels deep) is written small enough for `run --tree` to read at its default 16 MiB input limit:
// indentation by depth would make it tens of MB.
TEST(FormatLimits, DeepWideTreesAreWrittenWithinTheInputLimit) {
  const Vocabulary v = vocabulary();
  const std::size_t depth = 95, leaves = 40000;
  std::string g;
  for (std::size_t i = 1; i < depth; ++i) g += "s( ";
  for (std::size_t i = 0; i < leaves; ++i) g += "hand_empty ";
  for (std::size_t i = 1; i < depth; ++i) g += ") ";
  const GenomeParse tree = parse_genome(g, v);
  ASSERT_TRUE(tree.ok());
  for (const char* format : {"json", "xml", "genome"}) {
    SCOPED_TRACE(format);
    const auto text = format_tree(tree.tree, v, format);
    ASSERT_TRUE(text);
    EXPECT_LE(text->size(), std::size_t{16} << 20);
    const TreeParse back = load_tree_text(*text, v);
    ASSERT_TRUE(back.ok()) << back.error->message;
    EXPECT_EQ(back.tree, tree.tree);
  }
}

TEST(FormatLimits, ABtlogRefusesTreesWhoseNodeIdsWouldWrap) {
  const Vocabulary v = vocabulary();
  std::string g = "s(";
  for (std::size_t i = 0; i < kMaxBtlogNodes; ++i) g += " hand_empty";
  g += " )";
  const Tree big = parse_genome(g, v).tree;
  ASSERT_EQ(big.size(), kMaxBtlogNodes + 1);
  const std::string problem = trace_problem("t.btlog", big);
  EXPECT_NE(problem.find("at most 65535 nodes; this tree has 65536"), std::string::npos) << problem;
  EXPECT_EQ(trace_problem("t.jsonl", big), "");
  EXPECT_EQ(write_trace_file("/nonexistent/t.btlog", big, v, TraceRecorder{}), "/nonexistent/" + problem);
}

TEST(FormatLimits, AnXmlLeafIsWhatItsIdAndPortsSay) {
  const Vocabulary v = vocabulary();
  const std::string base = to_btcpp_xml(parse_genome("on(a,b)", v).tree, v);
  ASSERT_NE(base.find("name=\"on(a,b)\""), std::string::npos) << base;
  // The name names another leaf: an error at the element's line and column.
  std::string other = base;
  other.replace(other.find("name=\"on(a,b)\""), 14, "name=\"on(b,a)\"");
  TreeParse p = load_tree_text(other, v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("name='on(b,a)' contradicts <On> and its ports, which are the leaf 'on(a,b)'"),
            std::string::npos)
      << p.error->message;
  EXPECT_GT(p.error->line, 0u);
  EXPECT_GT(p.error->column, 0u);
  // A name that names nothing is an error too, not a silent fallback to the ports.
  std::string bogus = base;
  bogus.replace(bogus.find("name=\"on(a,b)\""), 14, "name=\"totally bogus\"");
  p = load_tree_text(bogus, v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("name='totally bogus' contradicts"), std::string::npos) << p.error->message;
  // Without a name the ID and ports decide; with the right one it reads.
  std::string unnamed = base;
  unnamed.erase(unnamed.find(" name=\"on(a,b)\""), 15);
  EXPECT_TRUE(load_tree_text(unnamed, v).ok()) << unnamed;
  EXPECT_TRUE(load_tree_text(base, v).ok());
}

TEST(FormatLimits, GenomeErrorsStopAtTheFirstBadTokenOfAHugeInput) {
  const Vocabulary v = vocabulary();
  const std::string parens(10u << 20, '(');
  // That it stops there, not after tokenising the rest, is bench_bt's to time
  // (BM_GenomeErrorOnHugeInput).
  const TreeParse p = load_tree_text(parens, v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("genome token 1: unexpected character '('"), std::string::npos) << p.error->message;
}

TEST(FormatLimits, AnEchoedTokenIsCutAndEscaped) {
  const Vocabulary v = vocabulary();
  const std::string name(5000, 'x');
  TreeParse p = load_tree_text(name, v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("unknown leaf '" + std::string(80, 'x') + "...'"), std::string::npos);
  EXPECT_LT(p.error->message.size(), 200u);
  p = load_tree_text(R"({"type":"condition","name":")" + name + "\"}", v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("unknown leaf '" + std::string(80, 'x') + "...'"), std::string::npos)
      << p.error->message.substr(0, 200);
  p = load_tree_text("s( \x1b[2J )", v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->message.find('\x1b'), std::string::npos) << "a control byte reached the message";
  EXPECT_NE(p.error->message.find("\\x1b"), std::string::npos) << p.error->message;
}

TEST(FormatLimits, AnUnclosedLeafIsNotCalledUnbalancedParentheses) {
  const Vocabulary v = vocabulary();
  const TreeParse p = load_tree_text("x(", v);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error->message.find("no ')' closes the arguments of 'x(', and 'x' is not a control node"),
            std::string::npos)
      << p.error->message;
}

TEST(FormatLimits, AGenomeWithAByteOrderMarkReadsAsXmlAndJsonDo) {
  const Vocabulary v = vocabulary();
  const TreeParse p = load_tree_text("\xEF\xBB\xBFs( hand_empty )", v);
  ASSERT_TRUE(p.ok()) << p.error->message;
  EXPECT_EQ(p.tree.size(), 2u);
}

}  // namespace
}  // namespace btforge::bt
