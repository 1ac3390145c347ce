// Deep trees (found by fuzz/fuzz_json): a recursive reader would overflow the stack on a JSON tree
// nested ~2000 levels deep, so every importer refuses trees deeper than
// kMaxTreeDepth with an error, and a tree at the limit imports, exports in every format and ticks.
#include <gtest/gtest.h>

#include <string>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_leaf_info;

Vocabulary small_vocabulary() {
  Vocabulary v;
  v.add_condition(make_leaf_info("hand_empty", {}, {}));
  v.add_action(make_leaf_info("pick", {"red", "table"}, {"x", "s"}));
  return v;
}

// `controls` nested Sequences around one leaf: depth controls + 1.
std::string nested_genome(std::size_t controls) {
  std::string out;
  for (std::size_t i = 0; i < controls; ++i) out += "s( ";
  out += "hand_empty ";
  for (std::size_t i = 0; i < controls; ++i) out += ") ";
  return out;
}

std::string nested_json(std::size_t controls) {
  std::string out;
  for (std::size_t i = 0; i < controls; ++i) out += R"({"type":"sequence","children":[)";
  out += R"({"type":"condition","name":"hand_empty"})";
  for (std::size_t i = 0; i < controls; ++i) out += "]}";
  return out;
}

class AlwaysTrue : public World {
 public:
  bool evaluate(LeafId) override { return true; }
  Status start(LeafId) override { return Status::Success; }
  Status resume(LeafId) override { return Status::Success; }
  void halt(LeafId) override {}
  void advance() override {}
};

TEST(DeepTrees, JsonFarTooDeepIsAnErrorNotACrash) {
  const Vocabulary v = small_vocabulary();
  for (std::size_t controls : {2000u, 3000u, 100000u}) {
    const TreeParse parsed = parse_json_tree(nested_json(controls), v);
    ASSERT_FALSE(parsed.ok()) << controls;
    EXPECT_NE(parsed.error->message.find("nested deeper than 1000 levels"), std::string::npos) << parsed.error->message;
    EXPECT_TRUE(parsed.tree.empty());
  }
}

TEST(DeepTrees, JsonErrorPointerNamesTheDeepNode) {
  const Vocabulary v = small_vocabulary();
  std::string text = nested_json(2);
  text.replace(text.find("hand_empty"), 10, "no_such");
  const TreeParse parsed = parse_json_tree(text, v);
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error->message.rfind("unknown leaf 'no_such'", 0), 0u) << parsed.error->message;
  EXPECT_EQ(parsed.error->line, 1U);
  EXPECT_EQ(parsed.error->column, text.find("\"no_such\"") + 1);
  const TreeParse document = tree_from_json(nlohmann::json::parse(text), v);
  ASSERT_FALSE(document.ok());
  EXPECT_EQ(document.error->message.rfind("/children/0/children/0/name: unknown leaf 'no_such'", 0), 0u)
      << document.error->message;
}

TEST(DeepTrees, GenomeFarTooDeepIsAnError) {
  const Vocabulary v = small_vocabulary();
  const GenomeParse parsed = parse_genome(nested_genome(100000), v);
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.errors.front().message.find("nested deeper than 1000 levels"), std::string::npos);
  // The error points at the first control token past the limit.
  EXPECT_EQ(parsed.errors.front().token, kMaxTreeDepth - 1);
}

TEST(DeepTrees, AtTheLimitImportsExportsAndTicks) {
  const Vocabulary v = small_vocabulary();
  const GenomeParse genome = parse_genome(nested_genome(kMaxTreeDepth - 1), v);
  ASSERT_TRUE(genome.ok()) << genome.errors.front().message;
  EXPECT_EQ(static_cast<std::size_t>(genome.tree.depth()), kMaxTreeDepth);

  const TreeParse json = parse_json_tree(nested_json(kMaxTreeDepth - 1), v);
  ASSERT_TRUE(json.ok()) << json.error->message;
  EXPECT_EQ(json.tree, genome.tree);
  EXPECT_EQ(parse_json_tree(to_json_text(genome.tree, v), v).tree, genome.tree);

  for (auto format : {TreeFormat::Text, TreeFormat::Genome, TreeFormat::Json, TreeFormat::Dot, TreeFormat::Xml})
    EXPECT_FALSE(format_tree(genome.tree, v, format).empty()) << tree_format_name(format);

  AlwaysTrue world;
  Executor executor(genome.tree);
  EXPECT_EQ(executor.tick(world), Status::Success);
}

TEST(DeepTrees, OneLevelPastTheLimitIsRefusedByEveryImporter) {
  const Vocabulary v = small_vocabulary();
  EXPECT_FALSE(parse_genome(nested_genome(kMaxTreeDepth), v).ok());
  EXPECT_FALSE(parse_json_tree(nested_json(kMaxTreeDepth), v).ok());
  EXPECT_FALSE(load_tree_text(nested_genome(kMaxTreeDepth), v).ok());
}

}  // namespace
}  // namespace btforge::bt
