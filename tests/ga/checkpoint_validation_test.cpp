// A checkpoint is validated as strictly as the flags and the domain: any edit of checkpoint.json
// or of the committed journal is "checkpoint damaged", and values that parse but are wrong (an
// empty population among them, on which --resume would crash) are refused even in a correctly
// sealed file, never crashing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/evolve.hpp"
#include "ga_fixture.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/sim/seed.hpp"

namespace btforge::ga {
namespace {

using testing::temp_dir;
using testing::tower;

GaConfig small_config() {
  GaConfig c;
  c.seed = 7;
  c.generations = 4;
  c.threads = 1;
  c.from = Seeding::Mixed;
  return c;
}

std::string finished_run(const std::string& name) {
  const std::string dir = temp_dir(name);
  EXPECT_EQ(testing::evolve_in(dir, tower().problem(), small_config()).status, EvolveStatus::Finished);
  return dir;
}

std::string damage(const std::string& dir) {
  const EvolveResult r = resume(tower().problem(), dir);
  EXPECT_EQ(r.status, EvolveStatus::InvalidInput);
  return r.message;
}

// Rewrites the checkpoint with `edit` applied and a valid checksum: what a buggy or hostile
// writer would leave.
void reseal(const std::string& dir, const std::function<void(nlohmann::json&)>& edit) {
  auto j = nlohmann::json::parse(testing::slurp(dir + "/checkpoint.json"));
  j.erase("checksum");
  edit(j);
  ASSERT_EQ(io::write_file_atomically(dir + "/checkpoint.json", checkpoint_file_text(j)), "");
}

TEST(CheckpointValidation, AFlippedByteThatKeepsTheJsonValidIsDamage) {
  const std::string dir = finished_run("flip");
  std::string text = testing::slurp(dir + "/checkpoint.json");
  const std::size_t at = text.find("\"wall_seconds\":") + 15;
  text[at] = text[at] == '1' ? '2' : '1';
  ASSERT_NO_THROW({
    const nlohmann::json still_json = nlohmann::json::parse(text);
    (void)still_json;
  });
  std::ofstream(dir + "/checkpoint.json", std::ios::binary) << text;
  EXPECT_NE(
      damage(dir).find("checkpoint damaged: " + dir + "/checkpoint.json: its content does not match its checksum"),
      std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CheckpointValidation, AnEditedJournalLineIsDamage) {
  const std::string dir = finished_run("journal");
  std::string text = testing::slurp(dir + "/run.journal");
  const std::size_t at = text.find("\"best\":") + 7;
  text[at] = text[at] == '1' ? '2' : '1';
  std::ofstream(dir + "/run.journal", std::ios::binary) << text;
  EXPECT_NE(damage(dir).find("run.journal: its committed lines do not match"), std::string::npos) << damage(dir);
  std::filesystem::remove_all(dir);
}

// The journal's hash is checked before its values are read (tests/fuzz_corpus, fuzz_checkpoint
// found it): an edit that breaks a line's JSON, or puts 1e99 where a count goes (a float to
// integer conversion out of range, undefined behaviour), is damage, not a journal line read.
TEST(CheckpointValidation, AnEditedJournalIsDamageBeforeItsValuesAreRead) {
  for (const char* edit : {"\"episodes\":1e99,", "\"episodes\":[,"}) {
    const std::string dir = finished_run("journal_values");
    std::string text = testing::slurp(dir + "/run.journal");
    const std::size_t at = text.find("\"episodes\":");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, text.find(',', at) + 1 - at, edit);
    std::ofstream(dir + "/run.journal", std::ios::binary) << text;
    const std::string message = damage(dir);
    EXPECT_NE(message.find("run.journal: its committed lines do not match"), std::string::npos)
        << edit << ": " << message;
    std::filesystem::remove_all(dir);
  }
}

// A float where a count goes, in a resealed file: nlohmann's cast of 1e99 or 6e19 to an integer
// is undefined behaviour (fuzz/fuzz_checkpoint.cpp under UBSan), and a journal count of 1e99 or
// 2.5 was read as some integer and the run resumed.
TEST(CheckpointValidation, SealedFloatsWhereCountsGoAreRefused) {
  for (const char* count : {"1e99", "2.5"}) {
    const std::string dir = finished_run("journal_float");
    std::string text = testing::slurp(dir + "/run.journal");
    const std::size_t at = text.find("\"episodes\":") + 11;
    text.replace(at, text.find(',', at) - at, count);
    std::ofstream(dir + "/run.journal", std::ios::binary) << text;
    std::uint64_t hash = kJournalHashStart;
    for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
      hash = sim::stable_hash(std::string(hex) + text.substr(start, end - start));
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    reseal(dir, [&](nlohmann::json& j) {
      j["journal"]["bytes"] = text.size();
      j["journal"]["hash"] = hex;
    });
    const std::string message = damage(dir);
    EXPECT_NE(message.find("a count that is not an integer"), std::string::npos) << count << ": " << message;
    std::filesystem::remove_all(dir);
  }
  const std::string dir = finished_run("sealed_float");
  reseal(dir, [](nlohmann::json& j) { j["vocabulary_hash"] = 6.0e19; });
  EXPECT_NE(damage(dir).find("field 'vocabulary_hash' does not hold a valid value"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CheckpointValidation, SealedButWrongValuesAreRefused) {
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  };
  const Case cases[] = {
      {"empty population", [](nlohmann::json& j) { j["population"] = nlohmann::json::array(); },
       "the population holds 0 genomes"},
      {"not in the cache", [](nlohmann::json& j) { j["population"][0] = "s( foo("; }, "was never evaluated"},
      {"not a genome", [](nlohmann::json& j) { j["best"] = "s( foo("; }, "'s( foo(' is not a genome"},
      {"negative generation", [](nlohmann::json& j) { j["generation"] = -5; }, "generation -5 is not in 0..3"},
      {"huge generation", [](nlohmann::json& j) { j["generation"] = 1e30; },
       "field 'generation' does not hold a valid value"},
      {"probability 7", [](nlohmann::json& j) { j["config"]["p_add"] = 7.0; }, "config: "},
      {"1000 elites", [](nlohmann::json& j) { j["config"]["elites"] = 1000; }, "checkpoint damaged"},
      {"negative count", [](nlohmann::json& j) { j["counters"]["episodes"] = -1; }, "field 'counters'"},
  };
  for (const Case& c : cases) {
    const std::string dir = finished_run("sealed");
    reseal(dir, c.edit);
    const std::string message = damage(dir);
    EXPECT_NE(message.find("checkpoint damaged"), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.message), std::string::npos) << c.what << ": " << message;
    std::filesystem::remove_all(dir);
  }
}

TEST(CheckpointValidation, AnUntouchedRunStillResumes) {
  const std::string dir = finished_run("untouched");
  ASSERT_TRUE(load_checkpoint(dir).state) << load_checkpoint(dir).error;
  ResumeOverrides more;
  more.generations = 6;
  EXPECT_EQ(resume(tower().problem(), dir, {}, more).status, EvolveStatus::Finished);
  std::filesystem::remove_all(dir);
}

// Lengths and files are checked before memory is taken: a sealed journal.bytes of 2^46 ended in
// std::bad_alloc, and so did a checkpoint.json linked to an endless device.
TEST(CheckpointValidation, AHugeJournalLengthOrAnEndlessCheckpointIsAnError) {
  const std::string dir = finished_run("huge_journal");
  reseal(dir, [](nlohmann::json& j) { j["journal"]["bytes"] = std::uint64_t{1} << 46; });
  EXPECT_NE(damage(dir).find("run.journal: shorter than the 70368744177664 bytes"), std::string::npos) << damage(dir);
  std::filesystem::remove(dir + "/checkpoint.json");
  std::filesystem::create_symlink("/dev/zero", dir + "/checkpoint.json");
  EXPECT_NE(damage(dir).find("input limit"), std::string::npos) << damage(dir);
  std::filesystem::remove_all(dir);
}

// Costs that overflow to infinity (sum_squares of costs above 1e154) were journalled as null, and
// the run could not be resumed.
TEST(CheckpointValidation, InfiniteCostsAreJournalledAndResumed) {
  const std::string dir = temp_dir("infinite_costs");
  Problem p = tower().problem();
  // Every cost ~1e200 or more, its square infinite: per node for a tree that reaches the goal,
  // per unmet goal literal for one that does not (btforge/ga/evaluation.cpp counts nodes only then).
  p.weights.per_node = 1e200;
  p.weights.per_unmet_goal = 1e200;
  ASSERT_EQ(testing::evolve_in(dir, p, small_config()).status, EvolveStatus::Finished);
  EXPECT_EQ(testing::slurp(dir + "/run.journal").find("null"), std::string::npos);
  const auto loaded = load_checkpoint(dir);
  ASSERT_TRUE(loaded.state) << loaded.error;
  EXPECT_TRUE(std::isinf(loaded.state->cache.find(loaded.state->best)->sum_squares));
  ResumeOverrides more;
  more.generations = 6;
  const EvolveResult resumed = resume(p, dir, {}, more);
  EXPECT_EQ(resumed.status, EvolveStatus::Finished) << resumed.message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btforge::ga
