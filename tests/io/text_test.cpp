// dump_json: valid JSON for any bytes (btforge/io/text.hpp).
#include <gtest/gtest.h>

#include "btforge/io/text.hpp"

namespace btforge::io {
namespace {

TEST(IoText, DumpJsonEscapesStrayBytesInValuesAndKeys) {
  const nlohmann::json j = {{"file", "k\xff.yaml"}, {"list", {"ok \xe2\x80\x9c", "cut \xe2\x80"}}, {"k\xc3", 1}};
  const std::string text = dump_json(j);
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_EQ(back["file"], "k\\xff.yaml");
  EXPECT_EQ(back["list"][0], "ok \xe2\x80\x9c");
  EXPECT_EQ(back["list"][1], "cut \\xe2\\x80");
  EXPECT_EQ(back["k\\xc3"], 1);
}

TEST(IoText, DumpJsonOfValidTextIsNlohmannsDump) {
  const nlohmann::json j = {{"a", {1, 2.5, "x\xc3\xa9"}}, {"b", nullptr}};
  EXPECT_EQ(dump_json(j, 2), j.dump(2));
}

}  // namespace
}  // namespace btforge::io
