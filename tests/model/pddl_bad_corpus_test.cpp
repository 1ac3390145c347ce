// The malformed-PDDL corpus: every file under tests/model/bad_pddl/ (but the good pair) has one
// line in EXPECTED.tsv (file, line, column, message fragment) and must fail to load with that
// error first. A file named problem_*.pddl is read as the problem of good-domain.pddl, any
// other as the domain of good-problem.pddl.
#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "btforge/model/pddl_reader.hpp"
#include "tests/model/corpus_manifest.hpp"

namespace btforge::model {
namespace {

const std::string kDir = BTFORGE_MODEL_BAD_PDDL_DIR;

using testing::Expected;

std::vector<Expected> read_manifest() { return testing::read_manifest(kDir + "/EXPECTED.tsv"); }

std::set<std::string> bad_files() {
  std::set<std::string> out;
  DIR* dir = opendir(kDir.c_str());
  if (!dir) return out;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".pddl") == 0 && name.rfind("good-", 0) != 0)
      out.insert(name);
  }
  closedir(dir);
  return out;
}

TEST(PddlBadCorpus, TheGoodPairLoads) {
  const LoadResult r = load_pddl_files(kDir + "/good-domain.pddl", kDir + "/good-problem.pddl");
  ASSERT_TRUE(r.domain.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  EXPECT_TRUE(r.diagnostics.empty());
}

TEST(PddlBadCorpus, EveryFileHasAnExpectation) {
  std::set<std::string> listed;
  for (const auto& e : read_manifest()) EXPECT_TRUE(listed.insert(e.file).second) << "listed twice: " << e.file;
  EXPECT_EQ(listed, bad_files());
  EXPECT_GE(listed.size(), 25u);
}

TEST(PddlBadCorpus, EachFileFailsWithItsExpectedError) {
  const auto manifest = read_manifest();
  ASSERT_FALSE(manifest.empty());
  for (const auto& e : manifest) {
    SCOPED_TRACE(e.file);
    const std::string path = kDir + "/" + e.file;
    const bool problem = e.file.rfind("problem_", 0) == 0;
    const LoadResult r = problem ? load_pddl_files(kDir + "/good-domain.pddl", path)
                                 : load_pddl_files(path, kDir + "/good-problem.pddl");
    EXPECT_FALSE(r.domain.has_value());
    std::string all;
    for (const auto& d : r.diagnostics) all += "\n  " + d.str();
    const auto it = std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                                 [](const Diagnostic& d) { return d.severity == Severity::Error; });
    ASSERT_NE(it, r.diagnostics.end());
    EXPECT_EQ(it->loc.file, path) << all;
    EXPECT_EQ(it->loc.line, e.line) << all;
    EXPECT_EQ(it->loc.column, e.column) << all;
    EXPECT_NE(it->message.find(e.fragment), std::string::npos) << all;
  }
}

}  // namespace
}  // namespace btforge::model
