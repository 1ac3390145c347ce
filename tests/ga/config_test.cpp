#include <gtest/gtest.h>

#include "btforge/ga/config.hpp"
#include "ga_fixture.hpp"

namespace btforge::ga {
namespace {

ConfigParse parse(const std::string& yaml) { return read_ga_config(YAML::Load(yaml)["ga"], "d.yaml"); }

TEST(GaConfig, ThesisDefaults) {
  const GaConfig c;
  EXPECT_EQ(c.population(), 16);
  EXPECT_EQ(c.generations, 200);
  EXPECT_DOUBLE_EQ(c.p_add, 0.4);
  EXPECT_DOUBLE_EQ(c.p_delete, 0.3);
  EXPECT_EQ(c.selection, SelectionMethod::Tournament);
  EXPECT_TRUE(validate(c).empty());
}

TEST(GaConfig, ReadsEveryKey) {
  const auto p = parse(R"(ga:
  elites: 1
  crossovers: 4
  mutations: 3
  generations: 50
  start_length: 7
  min_length: 3
  p_add: 0.5
  p_delete: 0.25
  p_control: 0.4
  p_up_node: 0.2
  p_guarded: 0.3
  p_subtree: 0.1
  p_front: 0.6
  switch_same_kind: true
  parsimony: 0.01
  control_nodes: [s, f, p2, "sm("]
  selection: elitist
  from: mixed
  keep_baseline: true
  allow_identical: true
  attempts: 20
  episodes: 5
  max_episodes: 20
  max_ticks: 300
  threads: 2
  seed: 77
)");
  ASSERT_TRUE(p.ok()) << p.diagnostics.front().str();
  const GaConfig& c = p.config;
  EXPECT_EQ(c.population(), 8);
  EXPECT_EQ(c.generations, 50);
  EXPECT_EQ(c.start_length, 7);
  EXPECT_EQ(c.min_length, 3);
  EXPECT_DOUBLE_EQ(c.p_delete, 0.25);
  EXPECT_DOUBLE_EQ(c.p_guarded, 0.3);
  EXPECT_DOUBLE_EQ(c.p_subtree, 0.1);
  EXPECT_DOUBLE_EQ(c.p_front, 0.6);
  EXPECT_TRUE(c.switch_same_kind);
  EXPECT_DOUBLE_EQ(c.parsimony, 0.01);
  EXPECT_EQ(c.control_nodes, (std::vector<std::string>{"s", "f", "p2", "sm"}));
  EXPECT_EQ(c.selection, SelectionMethod::Elitist);
  EXPECT_EQ(c.from, Seeding::Mixed);
  EXPECT_TRUE(c.keep_baseline);
  EXPECT_EQ(c.episode_cap(), 20);
  EXPECT_EQ(c.max_ticks, 300u);
  EXPECT_EQ(c.seed, 77u);
  // JSON round trip (checkpoints store the configuration).
  const GaConfig back = config_from_json(to_json(c));
  EXPECT_EQ(to_json(back), to_json(c));
}

TEST(GaConfig, GrammarOperatorsShareOneProbability) {
  GaConfig c;
  c.p_guarded = 0.7;
  c.p_subtree = 0.4;
  EXPECT_FALSE(validate(c).empty()) << "p_guarded + p_subtree above 1 leaves nothing to draw";
  c.p_subtree = 0.3;
  EXPECT_TRUE(validate(c).empty());
}

TEST(GaConfig, CheckpointsWithoutTheGrammarOperatorsRunWithout) {
  GaConfig c;
  c.p_guarded = 0.8;
  c.parsimony = 0.01;
  nlohmann::json j = to_json(c);
  for (const char* key : {"p_guarded", "p_subtree", "p_front", "switch_same_kind", "parsimony"}) j.erase(key);
  const GaConfig back = config_from_json(j);
  EXPECT_EQ(back.p_guarded, 0.0);
  EXPECT_EQ(back.parsimony, 0.0);
  EXPECT_FALSE(back.switch_same_kind);
}

TEST(GaConfig, PopulationSplitsTheThesisWay) {
  GaConfig c;
  c.set_population(16);
  EXPECT_EQ(c.elites, 2);
  EXPECT_EQ(c.crossovers, 6);
  EXPECT_EQ(c.mutations, 8);
  c.set_population(5);
  EXPECT_EQ(c.population(), 5);
  EXPECT_GE(c.elites, 1);
}

TEST(GaConfig, ErrorsNameLineAndColumn) {
  auto p = parse("ga:\n  generations: 10\n  p_add: 1.5\n");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.front().str(), "d.yaml:3:10: error: ga.p_add must be a probability within 0..1");
  p = parse("ga:\n  populaton: 10\n");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.front().loc.line, 2);
  EXPECT_EQ(p.diagnostics.front().loc.column, 3);
  EXPECT_NE(p.diagnostics.front().message.find("unknown ga parameter 'populaton'"), std::string::npos);
  p = parse("ga:\n  selection: roulette\n");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.front().loc.line, 2);
  p = parse("ga:\n  control_nodes: [s, x]\n");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics.front().loc.column, 22);
  p = parse("ga:\n  seed: -3\n");
  EXPECT_FALSE(p.ok());
  p = parse("ga:\n  p_add: 0.8\n  p_delete: 0.5\n");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.diagnostics.front().message.find("p_add + p_delete"), std::string::npos);
}

// A domain's numbers mean what the flags' do (cli/flag_checks.cpp): "010" is ten, not yaml-cpp's
// octal eight; hexadecimal, yes/off and an underflow to 0 are refused, as for a flag.
TEST(GaConfig, NumbersAndBooleansReadAsTheFlagsReadThem) {
  auto p = parse("ga:\n  generations: 010\n  population: 016\n  seed: 011\n");
  ASSERT_TRUE(p.ok()) << p.diagnostics.front().str();
  EXPECT_EQ(p.config.generations, 10);
  EXPECT_EQ(p.config.population(), 16);
  EXPECT_EQ(p.config.seed, 11u);
  for (const char* bad : {"ga:\n  generations: 0x10\n", "ga:\n  seed: 0x11\n", "ga:\n  keep_baseline: yes\n",
                          "ga:\n  keep_baseline: off\n", "ga:\n  distance_weight: 1e-400\n", "ga:\n  p_add: 0x1p-2\n",
                          "ga:\n  generations: +5\n"}) {
    p = parse(bad);
    ASSERT_FALSE(p.ok()) << bad;
    EXPECT_EQ(p.diagnostics.front().loc.line, 2) << bad;
  }
  p = parse("ga:\n  keep_baseline: false\n  distance_weight: 2.5e-3\n");
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p.config.keep_baseline);
  EXPECT_DOUBLE_EQ(p.config.distance_weight, 0.0025);
}

TEST(GaConfig, ARandomStartGetsTheScratchOperatorsUnlessTheSectionChoseSome) {
  const GaConfig scratch = scratch_operators({});
  // Nothing said about the operators: a random start gets the scratch ones, a seeded one not.
  auto p = parse("ga:\n  from: random\n  generations: 5\n");
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(chose_operators(p));
  GaConfig c = with_start_operators(p, p.config);
  EXPECT_DOUBLE_EQ(c.p_guarded, scratch.p_guarded);
  EXPECT_DOUBLE_EQ(c.parsimony, scratch.parsimony);
  EXPECT_EQ(c.generations, 5);
  p = parse("ga:\n  from: planner\n");
  EXPECT_DOUBLE_EQ(with_start_operators(p, p.config).p_guarded, 0.0);
  // Set to zero on purpose: the section's choice, kept, whichever key it is.
  for (const char* key : {"p_guarded", "p_front", "p_subtree", "parsimony"}) {
    p = parse(std::string("ga:\n  from: random\n  ") + key + ": 0\n");
    ASSERT_TRUE(p.ok()) << key;
    EXPECT_TRUE(chose_operators(p)) << key;
    c = with_start_operators(p, p.config);
    EXPECT_DOUBLE_EQ(c.p_guarded, 0.0) << key;
    EXPECT_DOUBLE_EQ(c.p_front, 0.0) << key;
    EXPECT_DOUBLE_EQ(c.parsimony, 0.0) << key;
  }
  p = parse("ga:\n  from: random\n  switch_same_kind: false\n");
  EXPECT_DOUBLE_EQ(with_start_operators(p, p.config).p_guarded, 0.0);
  // A flag's random start over a section that says nothing of the operators.
  p = parse("ga:\n  generations: 5\n");
  GaConfig flagged = p.config;
  flagged.from = Seeding::Random;
  EXPECT_DOUBLE_EQ(with_start_operators(p, flagged).p_guarded, scratch.p_guarded);
}

TEST(GaConfig, PruningTakesWhatTheGrammarOperatorsLeave) {
  // A section that asks for nearly every draw to be a guarded insertion stays valid with the
  // default p_prune, which then gets the rest.
  const auto p = parse("ga:\n  p_guarded: 0.9\n");
  ASSERT_TRUE(p.ok()) << p.diagnostics.front().str();
  EXPECT_DOUBLE_EQ(p.config.p_prune, GaConfig{}.p_prune);
  EXPECT_DOUBLE_EQ(scratch_operators({}).p_prune, 0.0);
  // A checkpoint written before the key ran without pruning and resumes so.
  nlohmann::json j = to_json(GaConfig{});
  j.erase("p_prune");
  EXPECT_DOUBLE_EQ(config_from_json(j).p_prune, 0.0);
  j.erase("pose_weight");
  EXPECT_DOUBLE_EQ(config_from_json(j).pose_weight, 1.0);
  // Likewise for the merging prune and the observed guards.
  j = to_json(scratch_operators({}));
  EXPECT_TRUE(config_from_json(j).prune_flattens);
  EXPECT_DOUBLE_EQ(config_from_json(j).p_observed, 0.5);
  j.erase("prune_flattens");
  j.erase("p_observed");
  EXPECT_FALSE(config_from_json(j).prune_flattens);
  EXPECT_DOUBLE_EQ(config_from_json(j).p_observed, 0.0);
  EXPECT_DOUBLE_EQ(GaConfig{}.p_observed, 0.0);  // seeded runs keep the thesis's guards
}

TEST(GaConfig, MissingSectionKeepsTheBase) {
  GaConfig base;
  base.generations = 3;
  const auto p = read_ga_config(YAML::Node(), "d.yaml", base);
  EXPECT_TRUE(p.ok());
  EXPECT_EQ(p.config.generations, 3);
}

TEST(GaConfig, FromADomainFile) {
  const std::string text = testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml") +
                           "\nga:\n  population: 8\n  generations: 12\n";
  auto loaded = model::load_domain_text(text, "t.yaml");
  ASSERT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics.front().str());
  const auto p = read_ga_config(*loaded.domain);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.config.population(), 8);
  EXPECT_EQ(p.config.generations, 12);
}

}  // namespace
}  // namespace btforge::ga
