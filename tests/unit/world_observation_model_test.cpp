#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "aloft/world/observation_model.hpp"

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kDraws = 100000;

// Binomial standard deviation of a rate p over n draws.
double binomial_sd(double p, double n) { return std::sqrt(p * (1.0 - p) / n); }

TEST(ObservationModel, LikelihoodsAreExactlyTheTable) {
  const ObservationModel model{SensorSpec{}};  // P_max 1, α 0.1, ε 0.01, β 0.1, γ 0.9
  EXPECT_DOUBLE_EQ(model.detection_likelihood(true, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(model.detection_likelihood(true, 3.0), 1.0 - 0.1 * 3.0);
  EXPECT_DOUBLE_EQ(model.detection_likelihood(true, 9.95), 0.01);  // 0.005 floored at ε
  EXPECT_DOUBLE_EQ(model.detection_likelihood(true, 50.0), 0.01);
  EXPECT_DOUBLE_EQ(model.detection_likelihood(false, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(model.no_detection_likelihood(true), 0.1);
  EXPECT_DOUBLE_EQ(model.no_detection_likelihood(false), 0.9);

  const SightBlockers blockers({Polygon({{20, -5}, {30, -5}, {30, 5}, {20, 5}})});
  const Camera camera({0.0, 0.0}, 0.0, kPi / 2, 60.0);
  const Vec2 seen(10.0, 0.0), hidden(40.0, 0.0), behind(-10.0, 0.0);
  const Vec2 detection(12.0, 0.0);
  EXPECT_DOUBLE_EQ(model.likelihood(camera, blockers, seen, detection), 1.0 - 0.1 * 2.0);
  EXPECT_DOUBLE_EQ(model.likelihood(camera, blockers, hidden, detection), 0.01);
  EXPECT_DOUBLE_EQ(model.likelihood(camera, blockers, behind, detection), 0.01);
  EXPECT_DOUBLE_EQ(model.likelihood(camera, blockers, seen, std::nullopt), 0.1);
  EXPECT_DOUBLE_EQ(model.likelihood(camera, blockers, hidden, std::nullopt), 0.9);

  const std::vector<double> x{10.0, 40.0, -10.0}, y{0.0, 0.0, 0.0};
  std::vector<double> weights{2.0, 2.0, 2.0};
  model.weigh(camera, blockers, x, y, detection, weights);
  EXPECT_DOUBLE_EQ(weights[0], 2.0 * 0.8);
  EXPECT_DOUBLE_EQ(weights[1], 2.0 * 0.01);
  EXPECT_DOUBLE_EQ(weights[2], 2.0 * 0.01);
}

TEST(ObservationModel, RejectsSpecsThatAreNotAModel) {
  SensorSpec spec;
  spec.gamma = 0.05;  // below β
  try {
    ObservationModel{spec};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("sensor.gamma"), std::string::npos) << error.what();
  }
  spec = SensorSpec{};
  spec.alpha_per_m = 0.0;
  EXPECT_THROW(ObservationModel{spec}, std::invalid_argument);
  spec = SensorSpec{};
  spec.p_max = std::nan("");
  EXPECT_THROW(ObservationModel{spec}, std::invalid_argument);
}

TEST(ObservationModel, VisibleAgentsAreDetectedWithProbabilityOneMinusBeta) {
  const ObservationModel model{SensorSpec{}};
  Rng rng(21);
  int detected = 0;
  for (int i = 0; i < kDraws; ++i) detected += model.draw_visible({50.0, 50.0}, rng).has_value();
  // Binomial sd sqrt(0.9 · 0.1 / 1e5) = 9.5e-4; 5 sd.
  EXPECT_NEAR(static_cast<double>(detected) / kDraws, 0.9, 5 * binomial_sd(0.9, kDraws));
}

TEST(ObservationModel, RadialNoiseFollowsItsPlanarDensity) {
  // Density of r ∝ r (P_max − α r) on [0, R], R = 10 m: CDF F(s) = 3 s² − 2 s³ with s = r / R.
  const ObservationModel model{SensorSpec{}};
  const Vec2 truth(50.0, 50.0);
  Rng rng(22);
  std::array<int, 10> bins{};
  Vec2 offset_sum(0.0, 0.0);
  int detections = 0;
  for (int i = 0; i < kDraws; ++i) {
    const auto detection = model.draw_visible(truth, rng);
    if (!detection) continue;
    ++detections;
    const Vec2 offset = *detection - truth;
    offset_sum += offset;
    const double r = offset.norm();
    ASSERT_LE(r, 10.0 + 1e-12);
    bins[std::min(9, static_cast<int>(r))] += 1;
  }
  auto cdf = [](double s) { return 3 * s * s - 2 * s * s * s; };
  for (int b = 0; b < 10; ++b) {
    const double p = cdf((b + 1) / 10.0) - cdf(b / 10.0);
    // Each bin's count is binomial(n, p): within 5 sd of n p.
    EXPECT_NEAR(bins[b], detections * p, 5 * std::sqrt(detections * p * (1 - p))) << "bin " << b;
  }
  // Uniform bearing: the mean offset is 0; per component var E[r²] / 2 = R² · 0.3 / 2 = 15 m².
  const double mean_sd = std::sqrt(15.0 / detections);
  EXPECT_NEAR(offset_sum.x() / detections, 0.0, 5 * mean_sd);
  EXPECT_NEAR(offset_sum.y() / detections, 0.0, 5 * mean_sd);
}

TEST(ObservationModel, InvisibleAgentsGiveSpuriousDetectionsAtRateOneMinusGamma) {
  const ObservationModel model{SensorSpec{}};
  const SightBlockers blockers({Polygon({{20, -5}, {30, -5}, {30, 5}, {20, 5}})});
  const Camera camera({0.0, 0.0}, 0.0, kPi / 2, 60.0);
  Rng rng(23);
  int detected = 0;
  for (int i = 0; i < kDraws; ++i)
    detected += model.draw(camera, blockers, {40.0, 0.0}, rng).has_value();
  // Binomial sd sqrt(0.1 · 0.9 / 1e5) = 9.5e-4; 5 sd.
  EXPECT_NEAR(static_cast<double>(detected) / kDraws, 0.1, 5 * binomial_sd(0.1, kDraws));
}

TEST(ObservationModel, SpuriousDetectionsAreUniformInTheFootprint) {
  const double heading = 2.5;  // an arbitrary direction, not aligned with the axes
  const Camera camera({30.0, -20.0}, heading, kPi / 2, 60.0);
  // The same sector a hair larger, so rounding at the exact border does not fail the check.
  const Camera slack(camera.position(), heading, kPi / 2 + 1e-9, 60.0 * (1 + 1e-12));
  Rng rng(24);
  const std::array<double, 4> quantiles{0.1, 0.25, 0.5, 0.9};
  std::array<int, 4> within{};
  int left_of_axis = 0;
  const Vec2 axis(std::cos(heading), std::sin(heading));
  for (int i = 0; i < kDraws; ++i) {
    const Vec2 p = ObservationModel::draw_in_footprint(camera, rng);
    ASSERT_TRUE(slack.in_view(p)) << p.transpose();
    const Vec2 offset = p - camera.position();
    const double r = offset.norm();
    // Radial CDF r² / R²: the fraction within R sqrt(q) is q.
    for (std::size_t k = 0; k < quantiles.size(); ++k)
      within[k] += r <= 60.0 * std::sqrt(quantiles[k]);
    left_of_axis += axis.x() * offset.y() - axis.y() * offset.x() > 0.0;
  }
  for (std::size_t k = 0; k < quantiles.size(); ++k) {
    // Binomial sd sqrt(q (1 − q) / n) ≤ 1.6e-3; 5 sd.
    EXPECT_NEAR(static_cast<double>(within[k]) / kDraws, quantiles[k],
                5 * binomial_sd(quantiles[k], kDraws));
  }
  EXPECT_NEAR(static_cast<double>(left_of_axis) / kDraws, 0.5, 5 * binomial_sd(0.5, kDraws));
}

}  // namespace
}  // namespace aloft
