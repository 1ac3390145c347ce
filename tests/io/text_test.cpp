// dump_json: valid JSON for any bytes; numbers read in decimal notation only (btforge/io/text.hpp).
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

TEST(IoText, DecimalWholeReadsALeadingZeroAsDecimalAndRefusesOtherBases) {
  std::uint64_t v = 0;
  EXPECT_TRUE(decimal_whole("010", v));
  EXPECT_EQ(v, 10u);  // std::stoull(s, nullptr, 0) and yaml-cpp read eight
  EXPECT_TRUE(decimal_whole("08", v));
  EXPECT_EQ(v, 8u);
  EXPECT_TRUE(decimal_whole("18446744073709551615", v));
  EXPECT_EQ(v, 18446744073709551615u);
  for (const char* bad : {"", "0x10", "+5", "-1", " 5", "5 ", "1e3", "18446744073709551616", "12a"})
    EXPECT_FALSE(decimal_whole(bad, v)) << bad;
}

TEST(IoText, DecimalNumberRefusesHexFloatsInfinityAndUnderflow) {
  double x = 0;
  EXPECT_TRUE(decimal_number("-0.5", x));
  EXPECT_DOUBLE_EQ(x, -0.5);
  EXPECT_TRUE(decimal_number(".25", x));
  EXPECT_DOUBLE_EQ(x, 0.25);
  EXPECT_TRUE(decimal_number("2e-3", x));
  EXPECT_DOUBLE_EQ(x, 0.002);
  EXPECT_TRUE(decimal_number("010", x));
  EXPECT_DOUBLE_EQ(x, 10.0);
  for (const char* bad : {"", "0x1p-1", "inf", "nan", "-inf", "1e-400", "1e400", " 1", "+1", "1,5", "1.5x"})
    EXPECT_FALSE(decimal_number(bad, x)) << bad;
}

}  // namespace
}  // namespace btforge::io
