// Checkpoint and resume identity: an interrupted run, resumed, ends exactly as an uninterrupted
// one, whether it was stopped cleanly, cancelled mid-generation or killed with SIGKILL.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/evolve.hpp"
#include "ga_fixture.hpp"
#include "btforge/io/atomic_file.hpp"
#include "run_compare.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {
namespace {

using testing::temp_dir;
using testing::tower;

GaConfig disturbed_config(int generations) {
  GaConfig c;
  c.seed = 2024;
  c.generations = generations;
  c.episodes = 2;
  c.threads = 1;
  c.from = Seeding::Mixed;
  return c;
}

// The checkpoint minus what legitimately differs between runs (wall time).
nlohmann::json comparable(nlohmann::json j) {
  j["counters"].erase("wall_seconds");
  j["config"].erase("threads");
  j["journal"].erase("bytes");  // history rows hold wall seconds, whose text length varies
  j["journal"].erase("hash");   // ... and so does their hash
  j.erase("checksum");
  return j;
}

// A run checkpointed in `dir` and stopped cleanly after `generations` complete generations.
EvolveResult stopped_after(int generations, const Problem& p, const GaConfig& c, const std::string& dir) {
  int generations_seen = 0;
  RunOptions o;
  o.out_dir = dir;
  o.progress = [&](const GenerationStats&) { ++generations_seen; };
  o.stop = [&] { return generations_seen >= generations; };
  return evolve(p, c, o);
}

// `c` run uninterrupted (checkpointed in `whole` unless it is empty) and again in `parts`, stopped
// after `stop_at` generations, handed to `between`, resumed with `overrides`: the resumed run
// ends as the uninterrupted one, and with `whole` their checkpoints hold the same evaluations.
void expect_resumed_as_whole(const Problem& p, const GaConfig& c, int stop_at, const std::string& whole,
                             const std::string& parts, const ResumeOverrides& overrides = {},
                             const std::function<void(const EvolveResult& stopped)>& between = {}) {
  const EvolveResult reference = whole.empty() ? evolve(p, c) : testing::evolve_in(whole, p, c);
  ASSERT_EQ(reference.status, EvolveStatus::Finished) << reference.message;
  const EvolveResult stopped = stopped_after(stop_at, p, c, parts);
  ASSERT_EQ(stopped.status, EvolveStatus::Interrupted);
  if (between) between(stopped);
  const EvolveResult resumed = resume(p, parts, {}, overrides);
  ASSERT_EQ(resumed.status, EvolveStatus::Finished) << resumed.message;
  testing::expect_same_run(reference, resumed);
  if (whole.empty()) return;
  const auto a = load_checkpoint(whole), b = load_checkpoint(parts);
  ASSERT_TRUE(a.state && b.state) << a.error << b.error;
  EXPECT_TRUE(a.state->cache == b.state->cache);
}

// Resuming on two threads never changes the result.
const ResumeOverrides kTwoThreads{/*threads=*/2, /*generations=*/std::nullopt};

TEST(Checkpoint, ABoundedCacheResumesAsAnUninterruptedRun) {
  // Entries evicted before the stop are in the journal: loading must evict them again.
  const Problem p = tower().problem(0.2);
  GaConfig c = disturbed_config(30);
  c.cache_generations = 3;
  const std::string whole = temp_dir("bwhole"), parts = temp_dir("bparts");
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_whole(p, c, 12, whole, parts));
  // Bounded: at most the last 3 generations' offspring plus the population, best and baseline.
  const auto a = load_checkpoint(whole);
  ASSERT_TRUE(a.state) << a.error;
  EXPECT_LE(a.state->cache.size(), static_cast<std::size_t>(4 * c.population() + 2));
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

// Cache lines in DIR/run.journal.
std::size_t journal_cache_lines(const std::string& dir) {
  std::ifstream in(dir + "/" + kJournalFile);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind("{\"cache\"", 0) == 0;
  return n;
}

TEST(Checkpoint, TheJournalStaysBoundedOverManyGenerations) {
  // Appended only, the journal would hold every evaluation ever made (about P lines a
  // generation); compacted, it holds at most twice what the bounded cache does, plus the slack.
  const Problem p = tower().problem(0.2);
  GaConfig c = disturbed_config(120);
  c.cache_generations = 3;
  const std::string dir = temp_dir("jbound");
  const EvolveResult r = testing::evolve_in(dir, p, c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  const auto loaded = load_checkpoint(dir);
  ASSERT_TRUE(loaded.state) << loaded.error;
  const std::size_t bound = 2 * (4 * static_cast<std::size_t>(c.population()) + 2) + kCompactSlack;
  EXPECT_LE(journal_cache_lines(dir), bound);
  EXPECT_GT(r.counters.evaluations, 3 * bound) << "the run evaluated too little to test the bound";
  EXPECT_EQ(loaded.state->history.size(), 120u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + kCompactJournalFile));
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ACompactedJournalNotYetRenamedIsFound) {
  // A kill after the checkpoint committed run.journal.compact and before the rename: the old
  // journal is still run.journal; loading takes the compacted file, and the resumed run ends as
  // an uninterrupted one.
  const Problem p = tower().problem(0.2);
  GaConfig c = disturbed_config(30);
  c.cache_generations = 3;
  const std::string whole = temp_dir("cwhole"), parts = temp_dir("cparts");
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_whole(p, c, 20, whole, parts, {}, [&](const EvolveResult&) {
    std::filesystem::rename(parts + "/" + kJournalFile, parts + "/" + kCompactJournalFile);
    std::ofstream(parts + "/" + kJournalFile) << "{\"generation\": \"an older journal\"}\n";
  }));
  EXPECT_FALSE(std::filesystem::exists(parts + "/" + kCompactJournalFile));
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

TEST(Checkpoint, StopAndResumeEqualsAnUninterruptedRun) {
  const Problem p = tower().problem(0.2);
  const GaConfig c = disturbed_config(30);
  const std::string whole = temp_dir("whole"), parts = temp_dir("parts");
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_whole(p, c, 7, whole, parts, kTwoThreads, [&](const EvolveResult& first) {
    EXPECT_EQ(first.generations, 7);
    EXPECT_TRUE(std::filesystem::exists(parts + "/summary.json")) << "outputs are written when interrupted too";
  }));
  const auto a = load_checkpoint(whole), b = load_checkpoint(parts);
  ASSERT_TRUE(a.state && b.state);
  EXPECT_EQ(comparable(to_json(*a.state)), comparable(to_json(*b.state)));
  EXPECT_EQ(a.state->history.size(), b.state->history.size());
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

TEST(Checkpoint, AScratchRunResumesAsAnUninterruptedOneOnAnyThreadCount) {
  // The grammar operators and the parsimony of selection are part of the checkpointed config.
  const Problem p = tower().problem();
  GaConfig c = scratch_operators({});
  c.from = Seeding::Random;
  c.set_population(20);
  c.generations = 25;
  c.threads = 1;
  c.seed = 5;
  const std::string parts = temp_dir("scratch_parts");
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_whole(p, c, 9, "", parts, kTwoThreads));
  std::filesystem::remove_all(parts);
}

TEST(Checkpoint, CancelledMidGenerationResumesFromTheLastCompleteOne) {
  const Problem p = tower().problem(0.2);
  const GaConfig c = disturbed_config(20);
  const EvolveResult reference = evolve(p, c);
  const std::string dir = temp_dir("cancel");
  int polls = 0;
  RunOptions o;
  o.out_dir = dir;
  o.stop = [&] { return ++polls > 400; };  // polled per episode: lands inside a generation
  const EvolveResult first = evolve(p, c, o);
  ASSERT_EQ(first.status, EvolveStatus::Interrupted);
  ASSERT_LT(first.generations, 20);
  const EvolveResult resumed = resume(p, dir);
  testing::expect_same_run(reference, resumed);
  std::filesystem::remove_all(dir);
}

// A world that takes its time, so the child is still running when it is killed.
class SlowWorld : public sim::SymbolicWorld {
 public:
  using SymbolicWorld::SymbolicWorld;
  void reset(std::uint64_t seed) override {
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    SymbolicWorld::reset(seed);
  }
};

TEST(Checkpoint, KilledWithSigkillAndResumedEqualsAnUninterruptedRun) {
  Problem p = tower().problem(0.2);
  GaConfig c = disturbed_config(150);
  const std::string dir = temp_dir("sigkill");
  std::filesystem::create_directories(dir);

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Problem slow = p;
    slow.make_world = []() -> std::unique_ptr<sim::EpisodeWorld> {
      auto w = std::make_unique<SlowWorld>(tower().grounded);
      w->set_action_failure_probability(0.2);
      return w;
    };
    RunOptions o;
    o.out_dir = dir;
    const EvolveResult r = evolve(slow, c, o);
    ::_exit(r.status == EvolveStatus::Finished ? 0 : 3);
  }
  // Kill it once a few generations are on disk, at whatever point it has reached.
  int generation = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (generation < 10 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const auto cp = load_checkpoint(dir);
    if (cp.state) generation = cp.state->generation;
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before it was killed";
  ASSERT_EQ(WTERMSIG(status), SIGKILL);

  const auto cp = load_checkpoint(dir);
  ASSERT_TRUE(cp.state) << cp.error << " (the rename keeps the last checkpoint whole)";
  EXPECT_GE(cp.state->generation, 10);
  EXPECT_LT(cp.state->generation, 149);

  const EvolveResult resumed = resume(p, dir);
  ASSERT_EQ(resumed.status, EvolveStatus::Finished) << resumed.message;
  const EvolveResult reference = evolve(p, c);
  testing::expect_same_run(reference, resumed);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ResumingAFinishedRunGivesItsResult) {
  const Problem p = tower().problem();
  GaConfig c = disturbed_config(8);
  const std::string dir = temp_dir("finished");
  const EvolveResult a = testing::evolve_in(dir, p, c);
  const EvolveResult b = resume(p, dir);
  testing::expect_same_run(a, b);
  // ... and more generations continue it.
  ResumeOverrides longer;
  longer.generations = 12;
  const EvolveResult d = resume(p, dir, {}, longer);
  EXPECT_EQ(d.generations, 12);
  c.generations = 12;
  testing::expect_same_run(evolve(p, c), d);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ATornJournalTailIsIgnoredAndOverwritten) {
  const Problem p = tower().problem(0.2);
  GaConfig c = disturbed_config(8);
  const std::string dir = temp_dir("torn");
  ASSERT_EQ(testing::evolve_in(dir, p, c).status, EvolveStatus::Finished);
  const auto committed = std::filesystem::file_size(dir + "/run.journal");
  {
    // What a kill in the middle of an append leaves behind.
    std::ofstream journal(dir + "/run.journal", std::ios::app | std::ios::binary);
    journal << "{\"cache\": {\"genome\": \"s( hand_e";
  }
  ASSERT_TRUE(load_checkpoint(dir).state);
  ResumeOverrides longer;
  longer.generations = 12;
  const EvolveResult resumed = resume(p, dir, {}, longer);
  ASSERT_EQ(resumed.status, EvolveStatus::Finished) << resumed.message;
  c.generations = 12;
  testing::expect_same_run(evolve(p, c), resumed);
  EXPECT_GT(std::filesystem::file_size(dir + "/run.journal"), committed);
  ASSERT_TRUE(load_checkpoint(dir).state) << load_checkpoint(dir).error;
  // A journal shorter than the checkpoint commits is an error, not a silent loss.
  std::filesystem::resize_file(dir + "/run.journal", committed / 2);
  const auto broken = load_checkpoint(dir);
  EXPECT_FALSE(broken.state);
  EXPECT_NE(broken.error.find("shorter"), std::string::npos) << broken.error;
  std::filesystem::remove_all(dir);
}

// The same leaves but another goal (the user edited the domain between two sessions) is another
// task: a resume would mix fitness values that meant two things.
TEST(Checkpoint, RefusesTheSameLeavesWithAnotherGoal) {
  const std::string dir = temp_dir("edited_goal");
  ASSERT_EQ(testing::evolve_in(dir, tower().problem(), disturbed_config(3)).status, EvolveStatus::Finished);
  std::string text = testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml");
  const std::string goal = ", pressed(green), pressed(blue)]";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.replace(text.find(goal), goal.size(), ", pressed(green)]");
  auto loaded = model::load_domain_text(text, "edited.yaml");
  ASSERT_TRUE(loaded.domain);
  auto grounded = model::ground(*loaded.domain);
  ASSERT_TRUE(grounded.grounded);
  const Problem edited = symbolic_problem(*grounded.grounded, *loaded.domain);
  ASSERT_EQ(vocabulary_hash(*edited.vocabulary), vocabulary_hash(tower().grounded.vocabulary));  // same leaves
  const EvolveResult r = resume(edited, dir);
  EXPECT_EQ(r.status, EvolveStatus::InvalidInput);
  EXPECT_NE(r.message.find("another task"), std::string::npos) << r.message;
  EXPECT_EQ(resume(tower().problem(), dir).status, EvolveStatus::Finished);  // the run's own task resumes
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, RefusesAnotherDomainOrGarbage) {
  const std::string dir = temp_dir("other");
  ASSERT_EQ(testing::evolve_in(dir, tower().problem(), disturbed_config(3)).status, EvolveStatus::Finished);
  testing::Tower blocks("domains/blocksworld4.yaml");
  Problem other = symbolic_problem(blocks.grounded, blocks.domain);
  const EvolveResult r = resume(other, dir);
  EXPECT_EQ(r.status, EvolveStatus::InvalidInput);
  EXPECT_NE(r.message.find("other leaves"), std::string::npos);
  ASSERT_EQ(io::write_file_atomically(dir + "/checkpoint.json", "{\"format\": 3}"), "");
  EXPECT_EQ(resume(tower().problem(), dir).status, EvolveStatus::InvalidInput);
  EXPECT_EQ(resume(tower().problem(), dir + "/nowhere").status, EvolveStatus::InvalidInput);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, RecordsTheWorldAndRefusesToResumeInAnother) {
  const std::string dir = temp_dir("world");
  ASSERT_EQ(testing::evolve_in(dir, tower().problem(0.2), disturbed_config(3)).status, EvolveStatus::Finished);
  const auto cp = load_checkpoint(dir);
  ASSERT_TRUE(cp.state) << cp.error;
  ASSERT_TRUE(cp.state->world);
  EXPECT_EQ(cp.state->world->name, "symbolic");
  EXPECT_EQ(cp.state->world->disturbances.action_failure_probability, 0.2);
  EXPECT_EQ(cp.state->world->disturbances.drop_probability, 0.0);
  const EvolveResult other = resume(tower().problem(0.1), dir);
  EXPECT_EQ(other.status, EvolveStatus::InvalidInput);
  EXPECT_NE(
      other.message.find("action failure 0.2, not in the symbolic world, drop 0.0, knock 0.0, action failure 0.1"),
      std::string::npos)
      << other.message;
  // A caller that does not describe its world is not checked.
  Problem undescribed = tower().problem(0.2);
  undescribed.world.reset();
  EXPECT_EQ(resume(undescribed, dir).status, EvolveStatus::Finished);
  std::filesystem::remove_all(dir);
}

// Version 1 had no checksum: deleting a run's checksum and calling it version 1 made an edited
// journal resume unnoticed. Such a file is refused, and says why.
TEST(Checkpoint, AVersionOneCheckpointIsRefused) {
  const Problem p = tower().problem(0.2);
  const GaConfig c = disturbed_config(12);
  const std::string dir = temp_dir("version_one");
  ASSERT_EQ(stopped_after(5, p, c, dir).status, EvolveStatus::Interrupted);
  auto j = nlohmann::json::parse(testing::slurp(dir + "/checkpoint.json"));
  j.erase("world");
  j.erase("checksum");
  j["journal"].erase("hash");
  j["version"] = 1;
  ASSERT_EQ(io::write_file_atomically(dir + "/checkpoint.json", j.dump()), "");
  const auto old = load_checkpoint(dir);
  EXPECT_FALSE(old.state);
  EXPECT_NE(old.error.find("checkpoint version 1 has no checksum"), std::string::npos) << old.error;
  EXPECT_EQ(resume(p, dir).status, EvolveStatus::InvalidInput);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, SignalsSetTheStopFlag) {
  clear_stop_request();
  install_stop_signal_handlers();
  EXPECT_FALSE(stop_requested());
  ::raise(SIGTERM);
  EXPECT_TRUE(stop_requested());
  clear_stop_request();
  install_stop_signal_handlers();
  ::raise(SIGINT);
  EXPECT_TRUE(stop_requested());
  clear_stop_request();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace btforge::ga
