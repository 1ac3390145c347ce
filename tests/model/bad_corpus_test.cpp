// The malformed-domain corpus: every file under tests/model/bad/ has one line in
// EXPECTED.tsv (file, line, column, message fragment) and must fail to load with that error.
#include <gtest/gtest.h>

#include <algorithm>
#include <dirent.h>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"
#include "tests/model/corpus_manifest.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::model {
namespace {

using testing::Expected;

std::vector<Expected> read_manifest() {
  return testing::read_manifest(std::string(BTFORGE_MODEL_BAD_DIR) + "/EXPECTED.tsv");
}

std::set<std::string> yaml_files() {
  std::set<std::string> out;
  DIR* dir = opendir(BTFORGE_MODEL_BAD_DIR);
  if (!dir) return out;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0) out.insert(name);
  }
  closedir(dir);
  return out;
}

TEST(BadCorpus, EveryFileHasAnExpectationAndTheCorpusIsLarge) {
  const auto manifest = read_manifest();
  std::set<std::string> listed;
  for (const auto& e : manifest) EXPECT_TRUE(listed.insert(e.file).second) << "listed twice: " << e.file;
  EXPECT_EQ(listed, yaml_files());
  EXPECT_GE(manifest.size(), 30u);
}

TEST(BadCorpus, EachFileFailsWithItsExpectedError) {
  const auto manifest = read_manifest();
  ASSERT_FALSE(manifest.empty());
  for (const auto& e : manifest) {
    SCOPED_TRACE(e.file);
    const std::string path = std::string(BTFORGE_MODEL_BAD_DIR) + "/" + e.file;
    const LoadResult r = load_domain_file(path);
    // Some files are only wrong once grounded (the --max-ground bound).
    std::vector<Diagnostic> diagnostics = r.diagnostics;
    bool failed = !r.domain.has_value();
    if (r.domain) {
      GroundLimits limits;
      limits.max_ground_actions = 1000;
      const GroundResult g = ground(*r.domain, limits);
      diagnostics.insert(diagnostics.end(), g.diagnostics.begin(), g.diagnostics.end());
      failed = !g.grounded.has_value();
    }
    EXPECT_TRUE(failed);
    const auto it = std::find_if(diagnostics.begin(), diagnostics.end(),
                                 [&](const Diagnostic& d) { return d.severity == Severity::Error; });
    ASSERT_NE(it, diagnostics.end());
    std::string all;
    for (const auto& d : diagnostics) all += "\n  " + d.str();
    // The first error is the expected one, on the exact token.
    EXPECT_EQ(it->loc.file, path);
    EXPECT_EQ(it->loc.line, e.line) << all;
    EXPECT_EQ(it->loc.column, e.column) << all;
    EXPECT_NE(it->message.find(e.fragment), std::string::npos) << all;
  }
}

}  // namespace
}  // namespace btforge::model
