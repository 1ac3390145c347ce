// Bytes that are not UTF-8 (a typographic quote pasted into a genome, a stray byte in an XML
// tree, a file name: Linux names are bytes) never break a JSON answer: the character is quoted
// whole or its byte as \xNN, and every JSON document is valid (btforge/io/text.hpp dump_json).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

nlohmann::json parsed(const testing::CliResult& r) {
  EXPECT_FALSE(r.out.empty()) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j;
}

std::string first_error(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("errors") || j["errors"].empty()) return "";
  return j["errors"][0]["message"].get<std::string>();
}

TEST(CliNonUtf8, AGenomeWithATypographicQuoteQuotesTheWholeCharacter) {
  const auto r = run_cli("run domains/tower3.yaml --genome 's( \xe2\x80\x9c on(a,b) )' --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const nlohmann::json j = parsed(r);
  EXPECT_EQ(j["status"], "invalid") << r.out;
  EXPECT_NE(first_error(j).find("unexpected character '\xe2\x80\x9c'"), std::string::npos) << r.out;
  // The text form quotes it the same way, never the first byte alone.
  const auto text = run_cli("run domains/tower3.yaml --genome 's( \xe2\x80\x9c on(a,b) )'");
  EXPECT_NE(text.err.find("unexpected character '\xe2\x80\x9c'"), std::string::npos) << text.err;
  EXPECT_EQ(text.err.find("'\xe2'"), std::string::npos) << text.err;
}

TEST(CliNonUtf8, AStrayByteInAGenomeIsEscaped) {
  for (const std::string command : {"run", "show"}) {
    const std::string json = command == "show" ? " --format json" : " --json";
    const auto r = run_cli(command + " domains/tower3.yaml --genome 's( \xff )'" + json);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(first_error(parsed(r)).find("unexpected character '\\xff'"), std::string::npos) << r.out;
  }
}

TEST(CliNonUtf8, AnXmlTreeWithAStrayByteGivesTheJsonErrorObject) {
  const std::string dir = testing::fresh_test_dir("non_utf8_xml");
  std::ofstream(dir + "/badbyte.xml") << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">"
                                         "<Condition ID=\"On\xff\"/></BehaviorTree></root>\n";
  std::ofstream(dir + "/badbyte2.xml") << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">"
                                          "<Conditi\xc3 ID=\"x\"/></BehaviorTree></root>\n";
  for (const std::string file : {"badbyte.xml", "badbyte2.xml"}) {
    const auto r = run_cli("run domains/tower3.yaml --tree " + dir + "/" + file + " --json");
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    const std::string message = first_error(parsed(r));
    EXPECT_FALSE(message.empty()) << file << ": " << r.out;
    EXPECT_NE(message.find("\\x"), std::string::npos) << file << ": " << message;
    EXPECT_EQ(r.err.find('\xff'), std::string::npos) << r.err;
  }
}

// A directory holding a copy of tower3.yaml and a broken domain, both named with a \xff byte.
std::string odd_names_dir(const std::string& name) {
  const std::string dir = testing::fresh_test_dir(name);
  std::filesystem::copy_file(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml", dir + "/k\xff.yaml");
  std::ofstream(dir + "/t\xff.yaml") << "domain: t\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n"
                                        "actions:\n  go: {params: {s: spot}, add: [att(s)]}\ninit: []\ngoal: [at(a)]\n";
  return dir;
}

TEST(CliNonUtf8, AFileNameThatIsNotUtf8KeepsEveryJsonValid) {
  const std::string dir = odd_names_dir("non_utf8_names");
  const auto valid = run_cli("check '" + dir + "/k\xff.yaml' --json");
  EXPECT_EQ(valid.exit_code, 0) << valid.err;
  EXPECT_EQ(parsed(valid)["valid"], true) << valid.out;
  for (const std::string command : {"check", "plan", "run"}) {
    const auto r = run_cli(command + " '" + dir + "/t\xff.yaml' --json");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    const nlohmann::json j = parsed(r);
    ASSERT_TRUE(j.is_object()) << command << ": " << r.out;
    ASSERT_FALSE(j["errors"].empty()) << r.out;
    EXPECT_EQ(j["errors"][0]["file"], dir + "/t\\xff.yaml") << r.out;
  }
  const auto run = run_cli("run '" + dir + "/k\xff.yaml' --episodes 2 --json");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(parsed(run).is_object());
}

TEST(CliNonUtf8, CompareOfADomainWithSuchANameWritesItsWholeResultSet) {
  const std::string dir = odd_names_dir("non_utf8_compare");
  const auto r =
      run_cli("compare '" + dir + "/k\xff.yaml' --runs 1 --generations 2 --episodes 2 --out " + dir + "/cmp -q --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(parsed(r).is_object());
  for (const char* file : {"report.md", "comparison.csv", "comparison.json"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/cmp/" + file)) << file;
  std::ifstream in(dir + "/cmp/comparison.json");
  EXPECT_FALSE(nlohmann::json::parse(in, nullptr, false).is_discarded());
}

}  // namespace
}  // namespace btforge
