// The shared helpers of the scenario loader and the config parser (core/yaml_reading.hpp):
// exact values, the thresholds of suggestions, and each place where the two readers' behaviours
// are kept apart by a parameter.
#include "aloft/core/yaml_reading.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace aloft::yaml_reading {
namespace {

TEST(YamlReadingEditDistance, CountsSingleByteEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("n_obs", "n_obs"), 0u);
  EXPECT_EQ(edit_distance("n_ob", "n_obs"), 1u);  // insertion
  EXPECT_EQ(edit_distance("planer", "planner"), 1u);
  EXPECT_EQ(edit_distance("sead", "seed"), 1u);  // substitution
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3u);  // symmetric
  EXPECT_EQ(edit_distance("ab", "ba"), 2u);           // no transpositions
}

TEST(YamlReadingNearestKey, SuggestsOnlyWithinTwoEdits) {
  constexpr std::array<std::string_view, 3> kKeys = {"speed", "start", "camera_range"};
  EXPECT_EQ(nearest_key("sped", kKeys), "speed");  // 1 edit
  EXPECT_EQ(nearest_key("camera_rang", kKeys), "camera_range");
  EXPECT_EQ(nearest_key("camra_rnge", kKeys), "camera_range");  // 2 edits
  EXPECT_EQ(nearest_key("camr_rnge", kKeys), std::nullopt);     // 3 edits: noise, not a typo
  EXPECT_EQ(nearest_key("xyz", kKeys), std::nullopt);
  EXPECT_EQ(nearest_key("speed", kKeys), "speed");
  EXPECT_EQ(nearest_key("x", std::span<const std::string_view>()), std::nullopt);
}

TEST(YamlReadingNearestKey, TakesTheFirstOfTheClosestForBothCandidateTypes) {
  // "stat" is one edit from both "start" and "state"; the first listed wins.
  const std::vector<std::string> strings = {"state", "start"};
  EXPECT_EQ(nearest_key("stat", strings), "state");
  constexpr std::array<std::string_view, 2> kViews = {"start", "state"};
  EXPECT_EQ(nearest_key("stat", kViews), "start");
  // A closer candidate later in the list beats an earlier one.
  const std::vector<std::string> later = {"depthh", "depth"};
  EXPECT_EQ(nearest_key("dept", later), "depth");
}

TEST(YamlReadingPrintable, EscapesControlBytes) {
  for (const NonAscii mode : {NonAscii::keep_utf8, NonAscii::escape}) {
    EXPECT_EQ(printable("plain text: 1, [2]", mode), "plain text: 1, [2]");
    EXPECT_EQ(printable(std::string_view("a\0b", 3), mode), "a\\x00b");
    EXPECT_EQ(printable("\x01\t\n\r\x1b[2J\x7f", mode), "\\x01\\x09\\x0a\\x0d\\x1b[2J\\x7f");
  }
}

TEST(YamlReadingPrintable, KeepsValidUtf8OnlyWhenAskedTo) {
  const std::string cafe = "caf\xc3\xa9";        // 2-byte sequence
  const std::string euro = "\xe2\x82\xac";       // 3 bytes
  const std::string emoji = "\xf0\x9f\x9a\x81";  // 4 bytes
  EXPECT_EQ(printable(cafe, NonAscii::keep_utf8), cafe);
  EXPECT_EQ(printable(euro, NonAscii::keep_utf8), euro);
  EXPECT_EQ(printable(emoji, NonAscii::keep_utf8), emoji);
  EXPECT_EQ(printable(cafe, NonAscii::escape), "caf\\xc3\\xa9");
  EXPECT_EQ(printable(euro, NonAscii::escape), "\\xe2\\x82\\xac");
}

TEST(YamlReadingPrintable, EscapesInvalidUtf8InBothModes) {
  for (const NonAscii mode : {NonAscii::keep_utf8, NonAscii::escape}) {
    EXPECT_EQ(printable("caf\xe9", mode), "caf\\xe9");     // Latin-1, not UTF-8
    EXPECT_EQ(printable("\xff\xfe", mode), "\\xff\\xfe");  // never a UTF-8 byte
    EXPECT_EQ(printable("\xc3", mode), "\\xc3");           // cut short at the end
    EXPECT_EQ(printable("\xc3(", mode), "\\xc3(");         // not a continuation byte
    EXPECT_EQ(printable("\xc0\x80", mode), "\\xc0\\x80");  // overlong lead
    EXPECT_EQ(printable("\x80", mode), "\\x80");           // a lone continuation byte
    EXPECT_EQ(printable("\xe2\x82", mode), "\\xe2\\x82");  // 3-byte lead, 2 bytes
  }
}

TEST(YamlReadingNumbers, ReadsYamlCoreSchemaFloats) {
  for (const SignRule sign : {SignRule::plus_or_minus, SignRule::plus_then_minus}) {
    const auto read = [&](std::string_view text) { return parse_real(text, sign); };
    ASSERT_TRUE(read("1e3"));
    EXPECT_EQ(read("1e3")->value, 1000.0);
    EXPECT_FALSE(read("1e3")->out_of_range);
    EXPECT_EQ(read("-2.5")->value, -2.5);
    EXPECT_EQ(read("+2.5")->value, 2.5);
    EXPECT_EQ(read(".5")->value, 0.5);
    EXPECT_EQ(read("5.")->value, 5.0);
    EXPECT_EQ(read("1E-2")->value, 0.01);
    EXPECT_EQ(read("7")->value, 7.0);
    EXPECT_EQ(read(".inf")->value, HUGE_VAL);
    EXPECT_EQ(read("+.Inf")->value, HUGE_VAL);
    EXPECT_EQ(read("-.INF")->value, -HUGE_VAL);
    ASSERT_TRUE(read(".nan"));
    EXPECT_TRUE(std::isnan(read(".nan")->value));
    EXPECT_TRUE(std::isnan(read(".NaN")->value));
    for (std::string_view bad :
         {"0x10", "\"3\"", "'3'", "",    ".",     "-",     "1e",        "1e+",
          "e3",   "1_000", "inf", "nan", "-.nan", "+.nan", ".infinity", "1.2.3",
          " 1",   "1 ",    "++1", "1-2", "--1",   "+-.inf"})
      EXPECT_FALSE(read(bad)) << bad;
  }
}

TEST(YamlReadingNumbers, SaturatesAndFlagsNumbersBeyondADouble) {
  const auto huge = parse_real("1e999", SignRule::plus_or_minus);
  ASSERT_TRUE(huge);
  EXPECT_TRUE(huge->out_of_range);
  EXPECT_EQ(huge->value, HUGE_VAL);
  const auto negative = parse_real("-1e999", SignRule::plus_then_minus);
  ASSERT_TRUE(negative);
  EXPECT_TRUE(negative->out_of_range);
  EXPECT_EQ(negative->value, -HUGE_VAL);
  const auto tiny = parse_real("1e-400", SignRule::plus_then_minus);
  ASSERT_TRUE(tiny);
  EXPECT_TRUE(tiny->out_of_range);
  EXPECT_EQ(tiny->value, 0.0);
  const auto negative_tiny = parse_real("-1e-400", SignRule::plus_or_minus);
  ASSERT_TRUE(negative_tiny);
  EXPECT_TRUE(std::signbit(negative_tiny->value));
  EXPECT_FALSE(parse_real("1.7976931348623157e308", SignRule::plus_or_minus)->out_of_range);
}

TEST(YamlReadingNumbers, KeepsEachReadersSignRule) {
  // The scenario files' rule skips a '+' and then lets from_chars take a '-'; the config's does
  // not.
  ASSERT_TRUE(parse_real("+-5", SignRule::plus_then_minus));
  EXPECT_EQ(parse_real("+-5", SignRule::plus_then_minus)->value, -5.0);
  EXPECT_FALSE(parse_real("+-5", SignRule::plus_or_minus));
  EXPECT_FALSE(parse_real("+5", SignRule::minus_only));
  EXPECT_EQ(parse_real("-5", SignRule::minus_only)->value, -5.0);
}

TEST(YamlReadingNumbers, ReadsIntegersWithinTheirType) {
  EXPECT_EQ(parse_integer<int>("42", SignRule::minus_only), 42);
  EXPECT_EQ(parse_integer<int>("-42", SignRule::minus_only), -42);
  EXPECT_EQ(parse_integer<int>("+42", SignRule::minus_only), std::nullopt);      // scenario files
  EXPECT_EQ(parse_integer<std::int64_t>("+42", SignRule::plus_then_minus), 42);  // config files
  EXPECT_EQ(parse_integer<std::int64_t>("+-42", SignRule::plus_then_minus), -42);
  EXPECT_EQ(parse_integer<std::int64_t>("+-42", SignRule::plus_or_minus), std::nullopt);
  EXPECT_EQ(parse_integer<int>("3000000000", SignRule::minus_only), std::nullopt);  // overflow
  EXPECT_EQ(parse_integer<std::int64_t>("3000000000", SignRule::minus_only), 3000000000);
  EXPECT_EQ(parse_integer<std::int64_t>("9223372036854775808", SignRule::minus_only), std::nullopt);
  EXPECT_EQ(parse_integer<std::uint64_t>("18446744073709551615", SignRule::minus_only), UINT64_MAX);
  EXPECT_EQ(parse_integer<std::uint64_t>("18446744073709551616", SignRule::minus_only),
            std::nullopt);
  EXPECT_EQ(parse_integer<std::uint64_t>("-1", SignRule::minus_only), std::nullopt);
  for (std::string_view bad : {"", "+", "-", "0x10", "1e3", "1.0", "\"3\"", " 1", "1 ", "1_000"})
    EXPECT_EQ(parse_integer<std::int64_t>(bad, SignRule::plus_then_minus), std::nullopt) << bad;
}

TEST(YamlReadingNodes, QuotedScalarsAreStrings) {
  const YAML::Node root = YAML::Load("plain: 3\ndouble: \"3\"\nsingle: '3'\n");
  EXPECT_FALSE(is_quoted(root["plain"]));
  EXPECT_TRUE(is_quoted(root["double"]));
  EXPECT_TRUE(is_quoted(root["single"]));
  EXPECT_EQ(root["double"].Scalar(), "3");  // the text alone cannot tell
}

TEST(YamlReadingNodes, LinesAreOneBased) {
  const YAML::Node root = YAML::Load("# comment\na: 1\nb:\n  - x\n  - y\n");
  EXPECT_EQ(line_of(root), 2);
  EXPECT_EQ(line_of(root["a"]), 2);
  EXPECT_EQ(line_of(root["b"]), 4);
  EXPECT_EQ(line_of(root["b"][1]), 5);
  EXPECT_EQ(line_of(YAML::Mark::null_mark()), 0);
  EXPECT_EQ(line_of(YAML::Node()), 0);  // a node built in code has no position
}

TEST(YamlReadingNodes, DescribesNodesAndCutsLongScalarsPerReader) {
  const YAML::Node root = YAML::Load("list: [1]\nmap: {a: 1}\nempty:\nshort: abc\n");
  for (const Excerpt excerpt : {Excerpt::fits_40, Excerpt::first_40}) {
    EXPECT_EQ(describe(root["list"], excerpt), "a list");
    EXPECT_EQ(describe(root["map"], excerpt), "a map");
    EXPECT_EQ(describe(root["empty"], excerpt), "nothing");
    EXPECT_EQ(describe(root["short"], excerpt), "'abc'");
  }
  const std::string forty(40, 'x');
  EXPECT_EQ(quoted(forty, Excerpt::fits_40), "'" + forty + "'");
  EXPECT_EQ(quoted(forty, Excerpt::first_40), "'" + forty + "'");
  const std::string long_text = forty + "yz";
  EXPECT_EQ(quoted(long_text, Excerpt::fits_40), "'" + std::string(37, 'x') + "...'");
  EXPECT_EQ(quoted(long_text, Excerpt::first_40), "'" + forty + "...'");
  EXPECT_EQ(describe(YAML::Node(long_text), Excerpt::fits_40), "'" + std::string(37, 'x') + "...'");
}

TEST(YamlReadingDocuments, CountsDocumentsAndTheirLines) {
  EXPECT_TRUE(scan_documents("", 3).starts.empty());
  EXPECT_TRUE(scan_documents("# only a comment\n", 3).starts.empty());
  const DocumentScan one = scan_documents("a: 1\nb: 2\n", 3);
  ASSERT_EQ(one.starts.size(), 1u);
  EXPECT_EQ(one.starts[0].line, 1);
  EXPECT_EQ(one.second_line(), 0);
  EXPECT_EQ(one.restart_line(), 0);

  const DocumentScan two = scan_documents("a: 1\n---\nb: 2\n", 3);
  ASSERT_EQ(two.starts.size(), 2u);
  EXPECT_EQ(two.second_line(), 2);  // the "---" line
  EXPECT_EQ(two.restart_line(), 0);

  // At most `at_most` documents are walked.
  EXPECT_EQ(scan_documents("a: 1\n---\nb: 2\n---\nc: 3\n---\nd: 4\n", 3).starts.size(), 3u);
  EXPECT_EQ(scan_documents("a: 1\n---\nb: 2\n---\nc: 3\n", 2).starts.size(), 2u);
}

TEST(YamlReadingDocuments, AStrayCommaEndsInsteadOfLooping) {
  // At the top level, yaml-cpp 0.7 would start documents at the ',' for ever: the scan stops
  // and names the line.
  const DocumentScan loop = scan_documents(",\n", 3);
  EXPECT_EQ(loop.starts.size(), 3u);
  EXPECT_EQ(loop.restart_line(), 1);
  const DocumentScan after_a_list = scan_documents("- a\n, b\n", 3);
  EXPECT_EQ(after_a_list.restart_line(), 2);
  EXPECT_EQ(after_a_list.second_line(), 2);
  // After a block map yaml-cpp reports the ',' itself, at its line.
  try {
    scan_documents("a: 1\n,\n", 3);
    ADD_FAILURE() << "expected a YAML::Exception";
  } catch (const YAML::Exception& exception) {
    EXPECT_EQ(line_of(exception.mark), 2);
    EXPECT_EQ(exception.msg, "end of map not found");
  }
}

TEST(YamlReadingPaths, JoinsKeyPaths) {
  EXPECT_EQ(child_path("", "planner"), "planner");
  EXPECT_EQ(child_path("planner", "n_obs"), "planner.n_obs");
  EXPECT_EQ(child_path("agents[0]", "prior"), "agents[0].prior");
}

TEST(YamlReadingMessages, LeavesOutEmptyParts) {
  for (const EmptyReason mode : {EmptyReason::left_out, EmptyReason::separator_kept}) {
    EXPECT_EQ(located_message("f.yaml", 3, "a.b", "bad", mode), "f.yaml:3: a.b: bad");
    EXPECT_EQ(located_message("f.yaml", 0, "a.b", "bad", mode), "f.yaml: a.b: bad");
    EXPECT_EQ(located_message("f.yaml", 3, "", "bad", mode), "f.yaml:3: bad");
    EXPECT_EQ(located_message("", 0, "a.b", "bad", mode), "a.b: bad");
    EXPECT_EQ(located_message("", 0, "", "bad", mode), "bad");
    EXPECT_EQ(located_message("", 4, "", "bad", mode), ":4: bad");
    EXPECT_EQ(located_message("", 0, "", "", mode), "");
  }
  // Only an empty reason tells the two apart.
  EXPECT_EQ(located_message("f.yaml", 3, "a.b", "", EmptyReason::left_out), "f.yaml:3: a.b");
  EXPECT_EQ(located_message("f.yaml", 3, "a.b", "", EmptyReason::separator_kept),
            "f.yaml:3: a.b: ");
  EXPECT_EQ(located_message("f.yaml", 0, "", "", EmptyReason::left_out), "f.yaml");
  EXPECT_EQ(located_message("f.yaml", 0, "", "", EmptyReason::separator_kept), "f.yaml: ");
}

TEST(YamlReadingFiles, ReadsAFileOrSaysWhyNot) {
  EXPECT_EQ(read_capped_file("/nonexistent/x.yaml", "a scenario").problem,
            "cannot open: no such file");
  EXPECT_EQ(read_capped_file("/tmp", "a scenario").problem, "cannot read: is a directory");
  // Not a regular file: refused before a byte is read (issue 15: a FIFO blocked aloftd for ever).
  const FileText endless = read_capped_file("/dev/zero", "a config file");
  EXPECT_EQ(endless.problem, "cannot read: is a character device, not a regular file");
  EXPECT_TRUE(endless.text.empty());

  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("aloft_yaml_reading_test_" + std::to_string(::getpid()) + ".yaml");
  const std::string bytes("a: 1\n\0b\xff\n", 10);
  {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }
  const FileText file = read_capped_file(path.string(), "a scenario");
  std::filesystem::remove(path);
  EXPECT_EQ(file.problem, "");
  EXPECT_EQ(file.text, bytes);

  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(kMaxFileBytes + 100, '#');
  }
  const FileText large = read_capped_file(path.string(), "a config file");
  std::filesystem::remove(path);
  EXPECT_EQ(large.problem, "the file is larger than 1 MiB; a config file is a few kilobytes");
  EXPECT_EQ(large.text.size(), kMaxFileBytes + 1);  // one byte past the cap, no more
}

}  // namespace
}  // namespace aloft::yaml_reading
