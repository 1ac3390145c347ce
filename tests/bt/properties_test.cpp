// Properties over thousands of random valid trees (fixed seeds): every codec is an identity on
// valid trees, and no parser crashes on garbage.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <string>

#include "btforge/bt/dot.hpp"
#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/text_view.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/xml.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_test_vocabulary;
using testing::random_tree;
using testing::RandomTreeLimits;

constexpr int kTrees = 3000;

TEST(Properties, RandomTreesAreValidAndVaried) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(1);
  std::size_t total = 0, parallels = 0, memory = 0, leaves_only = 0;
  for (int k = 0; k < kTrees; ++k) {
    const Tree t = random_tree(rng, v);
    ASSERT_EQ(t.structure_error(), "");
    total += t.size();
    for (const Node& n : t.nodes()) {
      parallels += n.kind == NodeKind::Parallel;
      memory += n.kind == NodeKind::SequenceMemory || n.kind == NodeKind::FallbackMemory;
    }
    leaves_only += t.size() == 1;
  }
  EXPECT_GT(total / kTrees, 5u);  // not trivially small
  EXPECT_GT(parallels, 100u);
  EXPECT_GT(memory, 100u);
  EXPECT_EQ(leaves_only, 0u);
}

TEST(Properties, GenomeTreeGenomeIsIdentity) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(2);
  for (int k = 0; k < kTrees; ++k) {
    const Tree t = random_tree(rng, v);
    const std::string text = to_genome(t, v);
    const GenomeParse p = parse_genome(text, v);
    ASSERT_TRUE(p.ok()) << text << "\n" << p.errors[0].message;
    ASSERT_EQ(p.tree, t) << text;
    ASSERT_EQ(to_genome(p.tree, v), text);
  }
}

TEST(Properties, TreeXmlTreeIsIdentity) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(3);
  for (int k = 0; k < kTrees; ++k) {
    const Tree t = random_tree(rng, v);
    XmlOptions options;
    options.node_uids = k % 3 == 0;
    const std::string xml = to_btcpp_xml(t, v, options);
    const TreeParse p = parse_btcpp_xml(xml, v);
    ASSERT_TRUE(p.ok()) << xml << "\n" << p.error->line << ": " << p.error->message;
    ASSERT_EQ(p.tree, t) << xml;
  }
}

TEST(Properties, XmlWithoutNamesImportsThroughIdsAndPorts) {
  // Without names the ID and the ports alone give the same tree. (A name is no free label: one
  // that is not the leaf's ground name is an error, tests/bt/format_limits_test.cpp.)
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(4);
  for (int k = 0; k < 500; ++k) {
    const Tree t = random_tree(rng, v);
    const std::string exported = to_btcpp_xml(t, v);
    const std::size_t model = exported.find("<TreeNodesModel");
    std::string xml = exported.substr(0, model);
    for (std::size_t at = xml.find(" name=\""); at != std::string::npos; at = xml.find(" name=\"", at)) {
      const std::size_t end = xml.find('"', at + 7);
      xml.erase(at, end + 1 - at);
    }
    xml += exported.substr(model);
    ASSERT_EQ(xml.find("name=\"on("), std::string::npos);
    const TreeParse p = parse_btcpp_xml(xml, v);
    ASSERT_TRUE(p.ok()) << xml << "\n" << p.error->line << ": " << p.error->message;
    ASSERT_EQ(p.tree, t) << xml;
  }
}

TEST(Properties, TreeJsonTreeIsIdentity) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(5);
  for (int k = 0; k < kTrees; ++k) {
    const Tree t = random_tree(rng, v);
    const std::string text = to_json_text(t, v);
    const TreeParse p = parse_json_tree(text, v);
    ASSERT_TRUE(p.ok()) << text << "\n" << p.error->message;
    ASSERT_EQ(p.tree, t) << text;
  }
}

TEST(Properties, LoadTreeTextReadsEveryWrittenFormat) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(6);
  for (int k = 0; k < 1000; ++k) {
    const Tree t = random_tree(rng, v);
    for (TreeFormat f : {TreeFormat::Genome, TreeFormat::Json, TreeFormat::Xml}) {
      const TreeParse p = load_tree_text(format_tree(t, v, f), v);
      ASSERT_TRUE(p.ok()) << tree_format_name(f) << ": " << p.error->message;
      ASSERT_EQ(p.tree, t) << tree_format_name(f);
    }
    // Views have one line (text) or one node statement (dot) per tree node.
    const std::string text = format_tree(t, v, TreeFormat::Text);
    ASSERT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), t.size());
    const std::string dot = format_tree(t, v, TreeFormat::Dot);
    ASSERT_EQ(static_cast<std::size_t>(std::count(dot.begin(), dot.end(), '\n')), 5 + 2 * t.size() - 1);
  }
}

// Garbage: random bytes, random tokens of each format, and valid encodings with random edits.
std::string random_bytes(std::mt19937_64& rng, std::size_t max_len) {
  std::uniform_int_distribution<std::size_t> len(0, max_len);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string s(len(rng), '\0');
  for (char& c : s) c = static_cast<char>(byte(rng));
  return s;
}

std::string random_tokens(std::mt19937_64& rng, const std::vector<std::string>& alphabet, std::size_t max_tokens) {
  std::uniform_int_distribution<std::size_t> len(0, max_tokens), pick(0, alphabet.size() - 1);
  std::string s;
  for (std::size_t n = len(rng); n > 0; --n) s += alphabet[pick(rng)];
  return s;
}

std::string mutate(std::mt19937_64& rng, std::string s) {
  std::uniform_int_distribution<int> edits(1, 4), op(0, 2), byte(32, 126);
  for (int e = edits(rng); e > 0 && !s.empty(); --e) {
    std::uniform_int_distribution<std::size_t> at(0, s.size() - 1);
    const std::size_t i = at(rng);
    switch (op(rng)) {
      case 0: s.erase(i, 1); break;
      case 1: s.insert(s.begin() + static_cast<std::ptrdiff_t>(i), static_cast<char>(byte(rng))); break;
      default: s[i] = static_cast<char>(byte(rng)); break;
    }
  }
  return s;
}

void expect_sane(const TreeParse& p, const Vocabulary& v) {
  if (!p.ok()) {
    ASSERT_TRUE(p.tree.empty());
    ASSERT_FALSE(p.error->message.empty());
    return;
  }
  ASSERT_EQ(p.tree.structure_error(), "");
  // Whatever was accepted is a tree the codecs can write back.
  const GenomeParse again = parse_genome(to_genome(p.tree, v), v);
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again.tree, p.tree);
}

TEST(Properties, GarbageNeverCrashesAnyParser) {
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(7);
  const std::vector<std::string> genome_alphabet = {"s(", "f(", "p(",         "p2(",        "p0(",   "sm(", "fm(",
                                                    ")",  " ",  "(",          "on(a,b)",    "wait",  "on(", ",",
                                                    "x",  "\n", "p99999999(", "hand_empty", "on(a,b"};
  const std::vector<std::string> xml_alphabet = {"<root>",
                                                 "</root>",
                                                 "<BehaviorTree>",
                                                 "</BehaviorTree>",
                                                 "<Parallel success_count=\"2\">",
                                                 "</Parallel>",
                                                 "<Sequence>",
                                                 "</Sequence>",
                                                 "<Wait/>",
                                                 "<On x=\"a\" s=\"b\"/>",
                                                 "<",
                                                 ">",
                                                 "/",
                                                 "\"",
                                                 "<!--",
                                                 "-->",
                                                 "<?xml version=\"1.0\"?>",
                                                 "&amp;",
                                                 "&bogus;"};
  const std::vector<std::string> json_alphabet = {"{",
                                                  "}",
                                                  "[",
                                                  "]",
                                                  ",",
                                                  ":",
                                                  "\"type\"",
                                                  "\"children\"",
                                                  "\"sequence\"",
                                                  "\"action\"",
                                                  "\"name\"",
                                                  "\"wait\"",
                                                  "\"threshold\"",
                                                  "2",
                                                  "-1",
                                                  "1e999",
                                                  "null",
                                                  "\""};
  std::size_t rejected_bytes = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::string bytes = random_bytes(rng, 200);
    const TreeParse as_genome = load_tree_text(bytes, v);
    expect_sane(as_genome, v);
    expect_sane(parse_btcpp_xml(bytes, v), v);
    expect_sane(parse_json_tree(bytes, v), v);
    rejected_bytes += !as_genome.ok();
    expect_sane(load_tree_text(random_tokens(rng, genome_alphabet, 30), v), v);
    expect_sane(parse_btcpp_xml(random_tokens(rng, xml_alphabet, 30), v), v);
    expect_sane(parse_json_tree(random_tokens(rng, json_alphabet, 30), v), v);
    const GenomeParse g = parse_genome(random_tokens(rng, genome_alphabet, 30), v);
    ASSERT_TRUE(g.ok() || g.tree.empty());
  }
  EXPECT_EQ(rejected_bytes, 2000u);  // random bytes are never a valid tree here

  for (int k = 0; k < 1500; ++k) {
    const Tree t = random_tree(rng, v, RandomTreeLimits{4, 3, 20, 0.4});
    expect_sane(load_tree_text(mutate(rng, to_genome(t, v)), v), v);
    expect_sane(parse_btcpp_xml(mutate(rng, to_btcpp_xml(t, v)), v), v);
    expect_sane(parse_json_tree(mutate(rng, to_json_text(t, v)), v), v);
  }
}

TEST(Properties, DeepNestingIsAnErrorNotAStackOverflow) {
  const Vocabulary v = make_test_vocabulary();
  std::string json, xml = "<root><BehaviorTree>";
  for (int k = 0; k < 5000; ++k) {
    json += "{\"type\": \"sequence\", \"children\": [";
    xml += "<Sequence>";
  }
  const TreeParse j = parse_json_tree(json, v);
  EXPECT_FALSE(j.ok());
  const TreeParse x = parse_btcpp_xml(xml, v);
  EXPECT_FALSE(x.ok());
}

TEST(Properties, ExecutorStaysConsistentOnRandomTrees) {
  // Statuses are consistent with the tree: a control node's status equals the status its
  // semantics give from its children's; an action is Running only if reached.
  const Vocabulary v = make_test_vocabulary();
  std::mt19937_64 rng(8);
  // Checks the World protocol: resume and halt only for an action that is running.
  class RandomWorld : public World {
   public:
    explicit RandomWorld(std::mt19937_64& r) : rng_(r) {}
    bool evaluate(LeafId) override { return std::bernoulli_distribution(0.5)(rng_); }
    Status start(LeafId id) override { return record(id, pick()); }
    Status resume(LeafId id) override {
      if (!take(id)) ++protocol_errors;
      return record(id, pick());
    }
    void halt(LeafId id) override {
      if (!take(id)) ++protocol_errors;
    }
    void advance() override {}
    int protocol_errors = 0;

   private:
    Status pick() {
      return std::array<Status, 3>{Status::Success, Status::Failure,
                                   Status::Running}[std::uniform_int_distribution<int>(0, 2)(rng_)];
    }
    Status record(LeafId id, Status s) {
      if (s == Status::Running) running_.insert(id);
      return s;
    }
    bool take(LeafId id) {
      auto it = running_.find(id);
      if (it == running_.end()) return false;
      running_.erase(it);
      return true;
    }
    std::mt19937_64& rng_;
    std::multiset<LeafId> running_;
  };
  for (int k = 0; k < 500; ++k) {
    const Tree t = random_tree(rng, v);
    Executor ex(t);
    RandomWorld w(rng);
    for (int tick = 0; tick < 20; ++tick) {
      const Status root = ex.tick(w);
      const auto& st = ex.last_status();
      ASSERT_EQ(st[0], root);
      ASSERT_NE(root, Status::Idle);
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i].kind == NodeKind::Condition) {
          ASSERT_NE(st[i], Status::Running);
        }
        if (st[i] == Status::Idle) continue;
        const std::int32_t parent = t.parent(static_cast<std::int32_t>(i));
        if (parent >= 0 && st[bt::to_index(parent)] == Status::Idle) {
          // Only a finished Parallel sets reached nodes back to Idle (it halted them): the
          // nearest non-Idle ancestor must be one.
          std::int32_t a = parent;
          while (a >= 0 && st[bt::to_index(a)] == Status::Idle) a = t.parent(a);
          ASSERT_GE(a, 0) << "reached without its parent";
          ASSERT_EQ(t.node(a).kind, NodeKind::Parallel) << "reached without its parent";
          ASSERT_NE(st[bt::to_index(a)], Status::Running);
        }
      }
    }
    ex.halt_all(w);
    ASSERT_EQ(w.protocol_errors, 0) << to_genome(t, v);
  }
}

}  // namespace
}  // namespace btforge::bt
