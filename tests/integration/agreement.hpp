// What the HIL tests compare live missions with: the bench's values for the default scenario
// (written once per test run by the ctest hil_bench_reference, a fixture every agreement test
// requires), the sim's final score line, and the rank-sum test both agreement tests apply
// (expect_agreement, their one comparison). Pure functions over files and numbers but
// expect_agreement, which reports to GoogleTest: the test's thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace aloft::hil {

// The "value" of the sim's final JSON line in `text` (its stdout), if there is one.
std::optional<double> final_value(const std::string& text);

// The `value` column of an aloft-bench CSV, one per episode in order; empty if the file does not
// open or has no such column.
std::vector<double> bench_reference_values(const std::string& csv_file);

double mean_of(const std::vector<double>& values);

// The Mann-Whitney rank-sum test's z for samples a and b (the normal approximation, which is close
// for 8 and 30; values are continuous, so ties are left out): how far a's rank sum lies from what
// it would be were both samples drawn from one distribution.
double rank_sum_z(const std::vector<double>& a, const std::vector<double>& b);

// The normal's 99.5 % quantile: a two-sided 1 % test, so a CI run fails by chance once in a
// hundred.
constexpr double kZ995 = 2.576;

// What an agreement test records and prints.
struct Agreement {
  double live_mean = 0.0, bench_mean = 0.0, rank_sum_z = 0.0;
  double live_median = 0.0, bench_low = 0.0, bench_high = 0.0;
};

// The comparison of live episodes' values with the bench's (both non-empty): they must not differ
// in distribution by the two-sided rank-sum test at 1 % (|z| <= kZ995), and the live median must
// lie inside the bench's range (EXPECTs of the calling test). Prints a line that `label` starts
// ("over MAVLink: ", or "") and records live_mean, bench_mean and rank_sum_z as the test's
// properties.
Agreement expect_agreement(const std::vector<double>& live, const std::vector<double>& bench,
                           const std::string& label);

}  // namespace aloft::hil
