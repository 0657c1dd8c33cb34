// keyed_config (lib/include/aloft/core/keyed_config.hpp) over a config of its own, knowing neither
// aloftd's nor aloft-mavlink's: the builders, the YAML walk, the overrides and a relation.
#include "aloft/core/keyed_config.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace aloft::keyed_config {
namespace {

enum class Shape { round, square };

struct ToyConfig {
  struct {
    double low_m = 1.0;
    double high_m = 2.0;
    int count = 3;
  } range;
  struct {
    bool on = false;
    Shape shape = Shape::round;
    std::string channel = "TOY";
  } look;
};

struct ToyError {
  std::string file;
  int line = 0;
  std::string key_path;
  std::string reason;
};

struct ToyResult {
  std::optional<ToyConfig> config;
  std::vector<ToyError> errors;
};

KeyTable<ToyConfig> toy_table() {
  KeyTable<ToyConfig> keys("range:, look:");
  keys.real(
      "range.low_m", [](auto& c) -> auto& { return c.range.low_m; }, above_to(0, 100));
  keys.real(
      "range.high_m", [](auto& c) -> auto& { return c.range.high_m; }, between(0, 100));
  keys.integer(
      "range.count", [](auto& c) -> auto& { return c.range.count; }, 1, 9);
  keys.boolean(
      "look.on", [](auto& c) -> auto& { return c.look.on; });
  keys.choice<Shape>("look.shape", [](auto& c) -> auto& { return c.look.shape; },
                     {{Shape::round, "round"}, {Shape::square, "square"}});
  keys.token(
      "look.channel", [](auto& c) -> auto& { return c.look.channel; }, false);
  keys.relate("range.high_m", [](const ToyConfig& c) -> Reason {
    if (c.range.high_m < c.range.low_m)
      return "must be >= range.low_m, got " + real_text(c.range.high_m);
    return std::nullopt;
  });
  return keys;
}

std::vector<std::string> messages(const ToyResult& result) {
  std::vector<std::string> out;
  for (const ToyError& e : result.errors)
    out.push_back(e.file + ":" + std::to_string(e.line) + ": " + e.key_path + ": " + e.reason);
  return out;
}

TEST(KeyedConfig, TheTableKnowsItsKeysAndGroups) {
  const KeyTable<ToyConfig> keys = toy_table();
  EXPECT_EQ(keys.paths().size(), 6u);
  EXPECT_EQ(keys.children_of(""), (std::vector<std::string>{"range", "look"}));
  EXPECT_EQ(keys.children_of("look"), (std::vector<std::string>{"on", "shape", "channel"}));
  EXPECT_TRUE(keys.is_group("range"));
  EXPECT_FALSE(keys.is_group("range.count"));
  ASSERT_NE(keys.find("look.shape"), nullptr);
  EXPECT_EQ(keys.find("look.shape")->type, "round | square");
  EXPECT_EQ(keys.find("range.low_m")->constraint, "> 0 and <= 100");
  EXPECT_EQ(keys.find("nothing"), nullptr);
}

TEST(KeyedConfig, AFileIsReadOverTheBaseAndEveryProblemIsLocated) {
  const KeyTable<ToyConfig> keys = toy_table();
  const ToyResult good = keys.parse<ToyResult>(
      "range:\n  count: 7\nlook:\n  shape: square\n  on: True\n", "toy.yaml", ToyConfig{});
  ASSERT_TRUE(good.config) << messages(good).front();
  EXPECT_EQ(good.config->range.count, 7);
  EXPECT_EQ(good.config->look.shape, Shape::square);
  EXPECT_TRUE(good.config->look.on);
  EXPECT_EQ(good.config->range.low_m, 1.0);  // the base's

  const ToyResult bad =
      keys.parse<ToyResult>("range:\n  cont: 7\n  low_m: '3'\nlook:\n  shape: oval\n  count: 2\n",
                            "toy.yaml", ToyConfig{});
  EXPECT_FALSE(bad.config);
  EXPECT_EQ(messages(bad),
            (std::vector<std::string>{
                "toy.yaml:2: range.cont: unknown key 'cont' (did you mean 'count'?)",
                "toy.yaml:3: range.low_m: expected a number, got the string '3'",
                "toy.yaml:5: look.shape: expected one of round | square, got 'oval'",
                "toy.yaml:6: look.count: unknown key 'count' in 'look' (did you mean "
                "'range.count'?)"}));

  EXPECT_EQ(messages(keys.parse<ToyResult>("- a\n", "toy.yaml", ToyConfig{})),
            (std::vector<std::string>{
                "toy.yaml:1: : the top level must be a map of groups (range:, look:)"}));
}

TEST(KeyedConfig, ARelationIsCheckedOnceEveryKeyIsReadAtItsKeysLine) {
  const KeyTable<ToyConfig> keys = toy_table();
  EXPECT_EQ(
      messages(keys.parse<ToyResult>("range:\n  low_m: 5\n  high_m: 4\n", "toy.yaml", ToyConfig{})),
      (std::vector<std::string>{"toy.yaml:3: range.high_m: must be >= range.low_m, got 4"}));
  // Not while another problem stands: that one is the one to mend first.
  EXPECT_EQ(
      messages(keys.parse<ToyResult>("range:\n  low_m: 5\n  count: 0\n", "toy.yaml", ToyConfig{})),
      (std::vector<std::string>{"toy.yaml:3: range.count: must be 1 to 9, got 0"}));
  EXPECT_EQ(messages(keys.apply_overrides<ToyResult>(ToyConfig{}, {"low_m=5"})),
            (std::vector<std::string>{"--set:0: range.high_m: must be >= range.low_m, got 2"}));
}

TEST(KeyedConfig, OverridesTakeAnUnambiguousTail) {
  const KeyTable<ToyConfig> keys = toy_table();
  const ToyResult set =
      keys.apply_overrides<ToyResult>(ToyConfig{}, {"count=4", "look.on=false", "channel=OTHER"});
  ASSERT_TRUE(set.config);
  EXPECT_EQ(set.config->range.count, 4);
  EXPECT_EQ(set.config->look.channel, "OTHER");
  EXPECT_EQ(messages(keys.apply_overrides<ToyResult>(
                ToyConfig{}, {"cout=4", "range=1", "channel=a b", "count"})),
            (std::vector<std::string>{
                "--set cout=4:0: : unknown key 'cout' (did you mean 'count'?)",
                "--set range=1:0: : 'range' is a group of keys, not a key; give one of its keys",
                "--set channel=a b:0: look.channel: must be printable ASCII without spaces, got "
                "'a b'",
                "--set count:0: : expected KEY=VALUE"}));
}

}  // namespace
}  // namespace aloft::keyed_config
