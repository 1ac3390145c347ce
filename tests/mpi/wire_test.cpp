// The MPI evaluator's messages (btforge/ga/mpi/wire.hpp) against each other, without mpirun.
#include "btforge/ga/mpi/wire.hpp"

#include <gtest/gtest.h>

#include "btforge/bt/genome.hpp"
#include "tests/ga/ga_fixture.hpp"

namespace btforge::ga::mpi {
namespace {

using ga::testing::tower;

TEST(MpiWire, AUnitReadsBackAsItWasSent) {
  const bt::Vocabulary& v = tower().vocabulary();
  EvaluationBatch batch;
  batch.run_seed = 0xfeedULL;
  batch.common_draws = true;
  const std::string a = bt::to_genome(tower().solution(), v);
  const std::string b = "s( pick(red,table) place(red,target) )";
  batch.tasks.push_back({a, bt::parse_genome(a, v).tree, 5, 3});
  batch.tasks.push_back({b, bt::parse_genome(b, v).tree, 0, 2});
  std::vector<Job> jobs = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}};
  EpisodeSettings settings;
  settings.max_ticks = 1234;
  settings.until = sim::Until::Goal;  // not the default: must survive too
  settings.weights.per_node = 0.1;    // not exact in binary: must survive as hexadecimal text
  settings.weights.per_millimetre = 1.0 / 3.0;
  settings.distance_weight = 0.7;  // the GA's distance term (btforge/ga/distance.hpp) goes to the workers too
  settings.pose_weight = 0.3;
  // Jobs 1..4: the second and third episode of a, then both of b.
  const std::string text = encode_unit(77, batch, settings, jobs, 1, 4);
  std::uint64_t id = 0;
  EvaluationBatch back;
  EpisodeSettings got;
  ASSERT_EQ(decode_unit(text, v, id, back, got), "");
  EXPECT_EQ(id, 77u);
  EXPECT_EQ(back.run_seed, batch.run_seed);
  EXPECT_TRUE(back.common_draws);
  EXPECT_FALSE(back.run_seeds);
  EXPECT_TRUE(same_settings(got, settings));
  EXPECT_EQ(got.until, sim::Until::Goal);
  EXPECT_EQ(got.weights.per_millimetre, 1.0 / 3.0);
  EXPECT_EQ(got.distance_weight, 0.7);
  EXPECT_EQ(got.pose_weight, 0.3);
  ASSERT_EQ(back.tasks.size(), 2u);
  EXPECT_EQ(back.tasks[0].genome, a);
  EXPECT_EQ(back.tasks[0].first_episode, 6u);  // first_episode 5 + job k 1
  EXPECT_EQ(back.tasks[0].episodes, 2u);
  EXPECT_EQ(back.tasks[0].tree, tower().solution());
  EXPECT_EQ(back.tasks[1].genome, b);
  EXPECT_EQ(back.tasks[1].episodes, 2u);
}

TEST(MpiWire, BadUnitsAreNamed) {
  const bt::Vocabulary& v = tower().vocabulary();
  std::uint64_t id;
  EvaluationBatch batch;
  EpisodeSettings s;
  EXPECT_EQ(decode_unit("", v, id, batch, s), "empty unit");
  EXPECT_NE(decode_unit("x 1 2 3\n", v, id, batch, s).find("bad unit header"), std::string::npos);
  EXPECT_NE(decode_unit("u 1 2 3 status 0x1p+0 0x1p+0 0x1p+0 0x1p+0 0x1p+0 0x1p+0 0x0p+0 0x1p+0 0\n0 1 s( nosuch )\n",
                        v, id, batch, s)
                .find("genome"),
            std::string::npos);
}

TEST(MpiWire, TheHeldOutEpisodesSeedsAsTheRunCommandReadBack) {
  const bt::Vocabulary& v = tower().vocabulary();
  EvaluationBatch batch;
  batch.common_draws = true;
  batch.run_seeds = true;
  const std::string a = bt::to_genome(tower().solution(), v);
  batch.tasks.push_back({a, bt::parse_genome(a, v).tree, 0, 1});
  const std::vector<Job> jobs = {{0, 0}};
  std::uint64_t id = 0;
  EvaluationBatch back;
  EpisodeSettings got;
  ASSERT_EQ(decode_unit(encode_unit(1, batch, EpisodeSettings{}, jobs, 0, 1), v, id, back, got), "");
  EXPECT_TRUE(back.common_draws);
  EXPECT_TRUE(back.run_seeds);
}

TEST(MpiWire, ResultsReadBackExactlyAndOnlyWhole) {
  std::vector<std::vector<EpisodeSample>> results(2);
  results[0].push_back({12.5, sim::Outcome::Success, 321, true, 2.5});
  results[1].push_back({0.1, sim::Outcome::Timeout, 3000, false});
  results[1].push_back({7.0, sim::Outcome::Error, 5, false});
  const std::string reply = encode_results(9, results);
  std::uint64_t id = 0;
  ASSERT_TRUE(decode_result_id(reply.data(), reply.size(), id));
  EXPECT_EQ(id, 9u);
  std::vector<EpisodeSample> samples;
  ASSERT_TRUE(decode_results(reply.data(), reply.size(), 3, samples));
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].cost, 12.5);
  EXPECT_EQ(samples[0].run_cost, 2.5);
  EXPECT_EQ(samples[0].outcome, sim::Outcome::Success);
  EXPECT_TRUE(samples[0].goal_reached);
  EXPECT_EQ(samples[1].cost, 0.1);
  EXPECT_EQ(samples[1].ticks, 3000u);
  EXPECT_EQ(samples[2].outcome, sim::Outcome::Error);
  // A count that does not match the unit, or a truncated message, is refused.
  EXPECT_FALSE(decode_results(reply.data(), reply.size(), 2, samples));
  EXPECT_FALSE(decode_results(reply.data(), reply.size() - 1, 3, samples));
  EXPECT_FALSE(decode_result_id(reply.data(), 15, id));
}

}  // namespace
}  // namespace btforge::ga::mpi
