#include "csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace aloft::bench {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "aloft_bench_" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(BenchCsvTable, NumbersSurviveTheRoundTripBitForBit) {
  for (const double value : {0.1, -2.5e-300, 1.0 / 3.0, 6.02214076e23, 0.0, -0.0, 52.64}) {
    const auto back = parse_number(format_number(value));
    ASSERT_TRUE(back) << format_number(value);
    EXPECT_EQ(std::signbit(*back), std::signbit(value));
    EXPECT_EQ(*back, value) << format_number(value);
  }
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_TRUE(std::isnan(*parse_number(format_number(std::nan("")))));
  EXPECT_FALSE(parse_number("1.5x"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_integer("3.0"));
  EXPECT_EQ(*parse_integer("-42"), -42);
}

TEST(BenchCsvTable, QuotesWhatNeedsQuotingAndReadsItBack) {
  EXPECT_EQ(csv_line({"a", "b,c", "say \"hi\"", "two\nlines"}),
            "a,\"b,c\",\"say \"\"hi\"\"\",\"two\nlines\"");
  CsvTable table;
  table.header = {"config", "value"};
  table.rows = {{"depth=1 n_obs=2,3", "1.5"}, {"quote \"q\"", "-2"}, {"", "0"}};
  const std::string path = temp_path("roundtrip.csv");
  std::string error;
  ASSERT_TRUE(write_csv(path, table, error)) << error;
  const auto back = read_csv(path, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->header, table.header);
  EXPECT_EQ(back->rows, table.rows);
  EXPECT_EQ(back->column("value"), 1);
  EXPECT_EQ(back->column("nope"), -1);
  std::remove(path.c_str());
}

TEST(BenchCsvTable, BadFilesAreRefusedSayingWhere) {
  std::string error;
  EXPECT_FALSE(read_csv("/nonexistent/x.csv", error));
  EXPECT_NE(error.find("x.csv"), std::string::npos) << error;

  const std::string empty = temp_path("empty.csv");
  write_text(empty, "");
  EXPECT_FALSE(read_csv(empty, error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;

  const std::string ragged = temp_path("ragged.csv");
  write_text(ragged, "a,b\n1,2\n3\n");
  EXPECT_FALSE(read_csv(ragged, error));
  EXPECT_NE(error.find("3"), std::string::npos) << error;  // the line of the short row

  const std::string open_quote = temp_path("quote.csv");
  write_text(open_quote, "a,b\n1,\"2\n");
  EXPECT_FALSE(read_csv(open_quote, error));
  EXPECT_NE(error.find("quote"), std::string::npos) << error;
  for (const auto& path : {empty, ragged, open_quote}) std::remove(path.c_str());
}

}  // namespace
}  // namespace aloft::bench
