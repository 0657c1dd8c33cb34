// The programs' numeric option checks (tools/cli/command_line.hpp): finite numbers in range pass,
// and NaN, infinities, non-numbers and out-of-range values are refused with the value named —
// where CLI11's own Range and PositiveNumber let a NaN through.
#include "command_line.hpp"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <string>

namespace aloft::cli {
namespace {

// What the check says of `text`: empty when it passes.
std::string verdict(const CLI::Validator& check, std::string text) { return check(text); }

TEST(CliChecks, FiniteInPassesItsBoundsAndRefusesTheRest) {
  const CLI::Validator check = finite_in(0.01, 1000.0);
  EXPECT_EQ(verdict(check, "0.01"), "");
  EXPECT_EQ(verdict(check, "1000"), "");
  EXPECT_EQ(verdict(check, "0"), "'0' is not in [0.01, 1000]");
  EXPECT_EQ(verdict(check, "nan"), "'nan' is not a finite number");
  EXPECT_EQ(verdict(check, "inf"), "'inf' is not a finite number");
  EXPECT_EQ(verdict(check, "-inf"), "'-inf' is not a finite number");
  EXPECT_EQ(verdict(check, "ten"), "'ten' is not a number");
  // What the checks replace: CLI11's Range lets the NaN through.
  EXPECT_EQ(verdict(CLI::Range(0.01, 1000.0), "nan"), "");
}

TEST(CliChecks, PositiveAndNonNegativeRefuseNaNAndTheirWrongSide) {
  EXPECT_EQ(verdict(finite_positive(), "1e-9"), "");
  EXPECT_EQ(verdict(finite_positive(), "0"), "'0' is not > 0");
  EXPECT_EQ(verdict(finite_positive(), "NaN"), "'NaN' is not a finite number");
  EXPECT_EQ(verdict(finite_non_negative(), "0"), "");
  EXPECT_EQ(verdict(finite_non_negative(), "-0.5"), "'-0.5' is < 0");
  EXPECT_EQ(verdict(finite_non_negative(), "1e400"), "'1e400' is not a finite number");
}

}  // namespace
}  // namespace aloft::cli
