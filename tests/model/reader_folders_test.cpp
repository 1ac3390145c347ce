// The readers' internal headers (btforge/model/yaml_reader/*.hpp, btforge/model/pddl_reader/*.hpp) and the
// grounder's (btforge/model/grounder/*.hpp) are private: every other file reads a domain through
// btforge/model/domain.hpp or btforge/model/pddl_reader.hpp and grounds it through btforge/model/grounding.hpp, so a
// Reader or the Grounder can change without touching anyone else (docs/ARCHITECTURE.md, Readers
// and Grounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace btforge::model {
namespace {

namespace fs = std::filesystem;

const char* const kPrivateFolders[] = {"btforge/model/yaml_reader/", "btforge/model/pddl_reader/",
                                       "btforge/model/grounder/"};

// Every C++ file under `root` (build trees and hidden folders skipped) that includes a header of
// a private folder it is not in, as "file: folder".
std::vector<std::string> outside_includes(const fs::path& root) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory()) {
      if (name.rfind("build", 0) == 0 || name[0] == '.') it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (ext != ".cpp" && ext != ".hpp") continue;
    const std::string rel = fs::relative(it->path(), root).generic_string();
    std::ifstream in(it->path());
    std::stringstream text;
    text << in.rdbuf();
    for (const char* folder : kPrivateFolders) {
      if (rel.rfind(folder, 0) == 0) continue;
      if (text.str().find(std::string("#include \"") + folder) != std::string::npos) out.push_back(rel + ": " + folder);
    }
  }
  return out;
}

TEST(ReaderFolders, PrivateHeadersAreIncludedOnlyInsideTheirFolder) {
  const std::vector<std::string> offenders = outside_includes(BTFORGE_SOURCE_DIR);
  for (const std::string& o : offenders) ADD_FAILURE() << o;
  // The folders exist, so the scan looked at the right tree.
  EXPECT_TRUE(fs::exists(fs::path(BTFORGE_SOURCE_DIR) / "btforge/model/yaml_reader/reader.hpp"));
  EXPECT_TRUE(fs::exists(fs::path(BTFORGE_SOURCE_DIR) / "btforge/model/pddl_reader/reader.hpp"));
  EXPECT_TRUE(fs::exists(fs::path(BTFORGE_SOURCE_DIR) / "btforge/model/grounder/grounder.hpp"));
}

TEST(ReaderFolders, TheScanFindsAnIncludeFromOutside) {
  const fs::path root = fs::temp_directory_path() /
                        ("btforge_reader_folders_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(root);
  fs::create_directories(root / "btforge/model/yaml_reader");
  fs::create_directories(root / "btforge/model/grounder");
  fs::create_directories(root / "cli");
  fs::create_directories(root / "btforge/planner/search");
  fs::create_directories(root / "build/model");
  std::ofstream(root / "btforge/model/yaml_reader/types.cpp") << "#include \"btforge/model/yaml_reader/reader.hpp\"\n";
  std::ofstream(root / "build/model/generated.cpp") << "#include \"btforge/model/pddl_reader/reader.hpp\"\n";
  std::ofstream(root / "cli/check.cpp")
      << "#include \"btforge/model/domain.hpp\"\n#include \"btforge/model/pddl_reader/reader.hpp\"\n";
  std::ofstream(root / "btforge/model/grounder/actions.cpp") << "#include \"btforge/model/grounder/grounder.hpp\"\n";
  std::ofstream(root / "btforge/planner/search/search.cpp")
      << "#include \"btforge/model/grounder/for_each_binding.hpp\"\n";
  std::vector<std::string> offenders = outside_includes(root);
  fs::remove_all(root);
  std::sort(offenders.begin(), offenders.end());
  EXPECT_EQ(offenders, (std::vector<std::string>{"btforge/planner/search/search.cpp: btforge/model/grounder/",
                                                 "cli/check.cpp: btforge/model/pddl_reader/"}));
}

}  // namespace
}  // namespace btforge::model
