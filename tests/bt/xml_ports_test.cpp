// The XML reader's attribute rules: what BehaviorTree.CPP v4 refuses (a port the node's model
// does not declare) btforge refuses too, at the attribute, and what it hands to the node as is
// (a port value with spaces) is not silently changed.
#include <gtest/gtest.h>

#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_test_vocabulary;

std::string in_tree(const std::string& leaf) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + leaf + "\n</BehaviorTree>\n</root>";
}

TEST(XmlPorts, AnUndeclaredPortIsRefusedNamingTheNodesPorts) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse p = parse_btcpp_xml(in_tree("  <On name=\"on(a,b)\" x=\"a\" s=\"b\" extra=\"1\"/>"), v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->line, 3u);
  EXPECT_EQ(p.error->column, 34u);  // where extra= starts
  EXPECT_EQ(p.error->message, "<On> has no port 'extra' (ports: x, s)");
}

TEST(XmlPorts, AMisspeltPortNamesTheUnknownAndTheMissingPort) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse p = parse_btcpp_xml(in_tree("<On brick=\"a\" s=\"b\"/>"), v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->column, 5u);
  EXPECT_EQ(p.error->message, "<On> has no port 'brick' and misses the port 'x' (ports: x, s)");
}

TEST(XmlPorts, ANodeWithoutPortsSaysSo) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse p = parse_btcpp_xml(in_tree("<Wait x=\"a\"/>"), v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->message, "<Wait> has no port 'x' (it has no ports)");
  const TreeParse c = parse_btcpp_xml(in_tree("<ReactiveSequence size=\"2\"><Wait/></ReactiveSequence>"), v);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error->message, "<ReactiveSequence> has no port 'size' (it has no ports)");
  const TreeParse par = parse_btcpp_xml(in_tree("<Parallel success=\"1\"><Wait/></Parallel>"), v);
  ASSERT_FALSE(par.ok());
  EXPECT_EQ(par.error->message, "<Parallel> has no port 'success' (ports: success_count, failure_count)");
}

// BT.CPP's IsReservedAttribute / IsAllowedPortName (src/basic_types.cpp): `name`, `ID` and
// attributes that do not start with a letter are not ports; BT.CPP keeps the latter as metadata.
TEST(XmlPorts, WhatBtcppAcceptsIsAccepted) {
  const Vocabulary v = make_test_vocabulary();
  for (const char* leaf : {"<On name=\"on(a,b)\" x=\"a\" s=\"b\" _uid=\"7\" _description=\"grab\"/>",
                           "<Condition ID=\"On\" name=\"on(a,b)\" x=\"a\" s=\"b\"/>",
                           "<Parallel success_count=\"1\" failure_count=\"1\"><Wait/></Parallel>",
                           "<Sequence name=\"steps\" _uid=\"1\"><Wait/></Sequence>"}) {
    SCOPED_TRACE(leaf);
    const TreeParse p = parse_btcpp_xml(in_tree(leaf), v);
    EXPECT_TRUE(p.ok()) << p.error->message;
  }
}

// Pre- and post-condition scripts change what BT.CPP runs; btforge runs no scripts, so it would
// judge another tree than the robot runs.
TEST(XmlPorts, ScriptAttributesAreRefused) {
  const Vocabulary v = make_test_vocabulary();
  const TreeParse p = parse_btcpp_xml(in_tree("<Wait _skipIf=\"true\"/>"), v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->message,
            "<Wait>: the script attribute '_skipIf' has no btforge equivalent (btforge runs no BT.CPP scripts)");
}

}  // namespace
}  // namespace btforge::bt

namespace btforge::bt {
namespace {

// BT.CPP hands a port's string to the node as it is: " a" is another object than "a" there, so
// btforge must not trim it and judge the tree with "a".
TEST(XmlPorts, APortValueWithSpacesIsRefusedAtTheAttribute) {
  const Vocabulary v = testing::make_test_vocabulary();
  const TreeParse p = parse_btcpp_xml(in_tree("<On x=\" a\" s=\"b\"/>"), v);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error->line, 3u);
  EXPECT_EQ(p.error->column, 5u);
  EXPECT_EQ(p.error->message,
            "port x=\" a\" of <On> has spaces in its value; BT.CPP hands the value to the node as it is: write "
            "x=\"a\"");
  EXPECT_FALSE(parse_btcpp_xml(in_tree("<On x=\"a\" s=\"b \"/>"), v).ok());
  EXPECT_FALSE(parse_btcpp_xml(in_tree("<On x=\"a\" s=\"\tb\"/>"), v).ok());
  EXPECT_FALSE(parse_btcpp_xml(in_tree("<On x=\"a\" s=\"b c\"/>"), v).ok());
}

}  // namespace
}  // namespace btforge::bt
