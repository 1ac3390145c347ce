// Every field a command's JSON output has is named in docs/file-formats.md "Run files", so the
// documentation cannot fall behind the code again: each output's table lists its fields in the
// first column (`a`, `a.b` for a field of the object `a`, `a[].b` for one of each element of the
// array `a`), and a field whose children the table names may have only those.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using btforge::testing::fresh_test_dir;
using btforge::testing::read_all;
using btforge::testing::run_cli;

// A field path as the tables write it between backquotes: names of [a-z_], joined by '.', each
// optionally followed by "[]" (`results[].action_cost`). (No std::regex: GCC 12's -O1 sanitizer
// build warns inside <regex>, and CI builds with -Werror.)
bool is_field_path(const std::string& s) {
  if (s.empty() || s.front() == '.' || s.back() == '.') return false;
  char prev = '.';
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if ((c >= 'a' && c <= 'z') || c == '_') {
      if (prev == ']') return false;
    } else if (c == '.') {
      if (prev == '.') return false;
    } else if (c == '[') {
      if (prev == '.' || prev == ']' || i + 1 >= s.size() || s[i + 1] != ']') return false;
      ++i;
      prev = ']';
      continue;
    } else {
      return false;
    }
    prev = c;
  }
  return true;
}

// The field paths the table under `heading` (a whole line, "### run --json") names.
std::set<std::string> documented_fields(const std::string& heading) {
  std::ifstream in(std::string(BTFORGE_SOURCE_DIR) + "/docs/file-formats.md");
  std::set<std::string> fields;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind('#', 0) == 0) {
      if (inside) break;
      inside = line == heading;
      continue;
    }
    if (!inside || line.rfind("| ", 0) != 0) continue;
    const std::string first_cell = line.substr(2, line.find(" | ", 2) - 2);
    for (auto open = first_cell.find('`'); open != std::string::npos;) {
      const auto close = first_cell.find('`', open + 1);
      if (close == std::string::npos) break;
      const std::string quoted = first_cell.substr(open + 1, close - open - 1);
      if (is_field_path(quoted)) fields.insert(quoted);
      open = first_cell.find('`', close + 1);
    }
  }
  return fields;
}

bool has_documented_children(const std::set<std::string>& doc, const std::string& path) {
  for (const std::string& suffix : {path + ".", path + "[]"}) {
    const auto it = doc.lower_bound(suffix);
    if (it != doc.end() && it->rfind(suffix, 0) == 0) return true;
  }
  return false;
}

// The paths of `j` (at `prefix`) the table does not name.
void collect_undocumented(const nlohmann::json& j, const std::string& prefix, const std::set<std::string>& doc,
                          std::set<std::string>& out) {
  if (j.is_array()) {
    for (const auto& element : j) collect_undocumented(element, prefix + "[]", doc, out);
    return;
  }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (doc.count(path) == 0)
      out.insert(path);
    else if (has_documented_children(doc, path))
      collect_undocumented(it.value(), path, doc, out);
  }
}

// Fails the test, naming each field of `j` the table under `heading` leaves out.
void expect_documented(const nlohmann::json& j, const std::string& heading, const std::string& command) {
  const std::set<std::string> doc = documented_fields(heading);
  ASSERT_FALSE(doc.empty()) << "docs/file-formats.md has no field table under '" << heading << "'";
  std::set<std::string> missing;
  collect_undocumented(j, "", doc, missing);
  for (const std::string& field : missing)
    ADD_FAILURE() << command << " emits '" << field << "', which docs/file-formats.md '" << heading
                  << "' does not document";
}

nlohmann::json stdout_json(const std::string& args, int expected_exit = 0) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, expected_exit) << args << "\n" << r.err;
  return nlohmann::json::parse(r.out);
}

const std::string kPddl = "domains/pddl/blocksworld-domain.pddl domains/pddl/blocksworld-problem.pddl";

// The test itself: a field the table does not name is found.
TEST(CliJsonFields, AnUndocumentedFieldIsFound) {
  const std::set<std::string> doc = {"a", "b", "b.c", "d", "d[].e"};
  std::set<std::string> missing;
  collect_undocumented({{"a", {{"free", 1}}}, {"b", {{"c", 1}, {"x", 2}}}, {"d", {{{"e", 1}}, {{"y", 1}}}}, {"z", 0}},
                       "", doc, missing);
  EXPECT_EQ(missing, (std::set<std::string>{"b.x", "d[].y", "z"}));
}

TEST(CliJsonFields, PlanJsonIsDocumented) {
  const std::string heading = "### plan --json";
  const auto solved = stdout_json("plan domains/tower3.yaml --json --retry-failed-steps");
  EXPECT_EQ(solved["domain"], "tower3");
  EXPECT_EQ(solved["domain_file"], "domains/tower3.yaml");
  expect_documented(solved, heading, "plan --json");
  const auto pddl = stdout_json("plan " + kPddl + " --json");
  EXPECT_EQ(pddl["problem_file"], "domains/pddl/blocksworld-problem.pddl");
  EXPECT_TRUE(pddl.contains("problem")) << pddl.dump();
  expect_documented(pddl, heading, "plan --json (PDDL)");
  const std::string dir = fresh_test_dir("json_fields_plan");
  std::ofstream(dir + "/d.yaml") << "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n  lit: [spot]\n"
                                    "actions:\n  go:\n    params: {from: spot, to: spot}\n    pre: [at(from)]\n"
                                    "    add: [at(to)]\n    del: [at(from)]\n"
                                    "init: [at(a)]\ngoal: [at(b), lit(b)]\n";
  expect_documented(stdout_json("plan " + dir + "/d.yaml --json", 3), heading, "plan --json (no plan)");
}

TEST(CliJsonFields, CheckJsonIsDocumented) {
  const std::string heading = "### check --json";
  const auto yaml = stdout_json("check domains/tower3.yaml --json");
  EXPECT_EQ(yaml["domain_file"], "domains/tower3.yaml");
  expect_documented(yaml, heading, "check --json");
  expect_documented(stdout_json("check " + kPddl + " --json"), heading, "check --json (PDDL)");
}

TEST(CliJsonFields, RunJsonIsDocumented) {
  const std::string heading = "### run --json";
  expect_documented(stdout_json("run domains/tower3.yaml --json --episodes 3 --action-failure 0.3 --seed 2"), heading,
                    "run --json");
  expect_documented(
      stdout_json("run domains/tower3.yaml --json --episodes 2 --action-failure 0.3 --until status --replan"), heading,
      "run --json --replan");
  const auto pddl = stdout_json("run " + kPddl + " --json --episodes 1");
  EXPECT_EQ(pddl["domain_file"], "domains/pddl/blocksworld-domain.pddl");
  EXPECT_EQ(pddl["problem_file"], "domains/pddl/blocksworld-problem.pddl");
  expect_documented(pddl, heading, "run --json (PDDL)");
#ifdef BTFORGE_HAS_PHYSICS
  expect_documented(stdout_json("run domains/tower3.yaml --json --world physics --episodes 1 --drop 0.2"), heading,
                    "run --json --world physics");
#endif
}

TEST(CliJsonFields, EvolveSummaryIsDocumented) {
  const std::string heading = "### evolve --out DIR";
  const std::string dir = fresh_test_dir("json_fields_evolve");
  const auto printed = stdout_json(
      "evolve domains/tower3.yaml --json --quiet --generations 2 --population 4 "
      "--held-out 2 --action-failure 0.2 --seed 3 --out " +
      dir + "/yaml");
  EXPECT_EQ(nlohmann::json::parse(read_all(dir + "/yaml/summary.json")), printed);
  expect_documented(printed, heading, "evolve --json");
  const auto pddl = stdout_json("evolve " + kPddl + " --json --quiet --generations 1 --population 2 --seed 3");
  EXPECT_EQ(pddl["problem_file"], "domains/pddl/blocksworld-problem.pddl");
  expect_documented(pddl, heading, "evolve --json (PDDL)");
}

TEST(CliJsonFields, ComparisonJsonIsDocumented) {
  const std::string heading = "### compare --out DIR";
  const std::string dir = fresh_test_dir("json_fields_compare");
  const std::string small = " --json --quiet --runs 1 --generations 2 --population 4 --episodes 3 --out ";
  expect_documented(stdout_json("compare domains/tower3.yaml" + small + dir + "/yaml", 0), heading, "compare --json");
  // PDDL: named as every other command names it, not "blocksworld/PROBLEM" in `domain`.
  const auto pddl = stdout_json("compare " + kPddl + small + dir + "/pddl");
  const auto plan = stdout_json("plan " + kPddl + " --json");
  EXPECT_EQ(pddl["domain"], plan["domain"]);
  EXPECT_EQ(pddl["problem"], plan["problem"]);
  EXPECT_EQ(pddl["domain_file"], "domains/pddl/blocksworld-domain.pddl");
  EXPECT_EQ(pddl["problem_file"], "domains/pddl/blocksworld-problem.pddl");
  expect_documented(pddl, heading, "compare --json (PDDL)");
}

}  // namespace
