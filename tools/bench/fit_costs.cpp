#include "fit_costs.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

namespace aloft::bench {

const std::array<const char*, kCostTerms> kCostColumns = {
    "plans", "utility_evaluations", "utility_particle_terms", "simulation_steps",
    "simulation_particle_steps"};
const std::array<const char*, kCostTerms> kCostKeys = {
    nullptr, "utility_evaluation_cost_s", "utility_particle_cost_s", "simulation_step_cost_s",
    "simulation_particle_cost_s"};

namespace {

struct Design {
  Eigen::MatrixXd x;  // rows already scaled by sqrt(weight)
  Eigen::VectorXd y;
  double total_time_s = 0.0;
  long long plans = 0;
};

std::optional<Design> design_of(const CsvTable& table, std::string& error) {
  const int sd = table.column("simulated_dynamics.sd");
  const int time = table.column("deliberation_s");
  std::array<int, kCostTerms> columns{};
  for (std::size_t t = 0; t < kCostTerms; ++t) columns[t] = table.column(kCostColumns[t]);
  if (sd < 0 || time < 0) {
    error = "the CSV lacks simulated_dynamics.sd or deliberation_s (not an aloft-bench CSV?)";
    return std::nullopt;
  }
  for (std::size_t t = 0; t < kCostTerms; ++t) {
    if (columns[t] < 0) {
      error = std::string("the CSV lacks the column ") + kCostColumns[t];
      return std::nullopt;
    }
  }
  std::vector<std::array<double, kCostTerms + 1>> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row[static_cast<std::size_t>(sd)] != "measured") continue;
    std::array<double, kCostTerms + 1> values{};
    for (std::size_t t = 0; t <= kCostTerms; ++t) {
      const int column = t < kCostTerms ? columns[t] : time;
      const auto value = parse_number(row[static_cast<std::size_t>(column)]);
      if (!value || !std::isfinite(*value) || *value < 0.0) {
        error = "row " + std::to_string(r + 2) + ", column " + table.header[column] +
                ": not a finite non-negative number";
        return std::nullopt;
      }
      values[t] = *value;
    }
    if (values[0] > 0.0) rows.push_back(values);
  }
  if (rows.size() < 2 * kCostTerms) {
    error = "only " + std::to_string(rows.size()) +
            " episodes with plans under sd = measured; the fit needs at least " +
            std::to_string(2 * kCostTerms) + " (run aloft-bench --sd measured --csv first)";
    return std::nullopt;
  }
  Design design;
  design.x.resize(static_cast<Eigen::Index>(rows.size()), kCostTerms);
  design.y.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double scale = 1.0 / std::sqrt(rows[r][0]);
    for (std::size_t t = 0; t < kCostTerms; ++t) {
      design.x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = rows[r][t] * scale;
    }
    design.y(static_cast<Eigen::Index>(r)) = rows[r][kCostTerms] * scale;
    design.total_time_s += rows[r][kCostTerms];
    design.plans += static_cast<long long>(rows[r][0]);
  }
  return design;
}

// The terms whose bit is set in `mask`, in order, and the design matrix of just those columns.
std::vector<Eigen::Index> terms_of(unsigned mask) {
  std::vector<Eigen::Index> kept;
  for (std::size_t t = 0; t < kCostTerms; ++t) {
    if (mask & (1u << t)) kept.push_back(static_cast<Eigen::Index>(t));
  }
  return kept;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& x, const std::vector<Eigen::Index>& kept) {
  Eigen::MatrixXd sub(x.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    sub.col(static_cast<Eigen::Index>(k)) = x.col(kept[k]);
  return sub;
}

}  // namespace

std::optional<CostFit> fit_costs(const CsvTable& table, std::string& error) {
  const auto design = design_of(table, error);
  if (!design) return std::nullopt;
  const Eigen::MatrixXd& x = design->x;
  const Eigen::VectorXd& y = design->y;
  const auto n = x.rows();

  double best_residual = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best(kCostTerms);
  unsigned best_mask = 0;
  for (unsigned mask = 1; mask < (1u << kCostTerms); ++mask) {
    const std::vector<Eigen::Index> kept = terms_of(mask);
    const Eigen::MatrixXd sub = columns(x, kept);
    const Eigen::VectorXd solution = sub.colPivHouseholderQr().solve(y);
    if ((solution.array() < 0.0).any() || !solution.allFinite()) continue;
    const double residual = (sub * solution - y).squaredNorm();
    if (residual < best_residual) {
      best_residual = residual;
      best_mask = mask;
      best.setZero();
      for (std::size_t k = 0; k < kept.size(); ++k)
        best(kept[k]) = solution(static_cast<Eigen::Index>(k));
    }
  }
  if (best_mask == 0) {
    error = "no fit with non-negative unit costs (are the CSV's times all zero?)";
    return std::nullopt;
  }

  CostFit fit;
  fit.episodes = static_cast<std::size_t>(n);
  fit.plans = design->plans;
  for (std::size_t t = 0; t < kCostTerms; ++t) {
    fit.seconds[t] = best(static_cast<Eigen::Index>(t));
    fit.held_at_zero[t] = !(best_mask & (1u << t));
  }
  const std::vector<Eigen::Index> kept = terms_of(best_mask);
  const Eigen::MatrixXd sub = columns(x, kept);
  const auto dof = static_cast<double>(n - static_cast<Eigen::Index>(kept.size()));
  const double sigma_squared = dof > 0.0 ? best_residual / dof : 0.0;
  const Eigen::MatrixXd covariance =
      sigma_squared * (sub.transpose() * sub).completeOrthogonalDecomposition().pseudoInverse();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    fit.standard_error[static_cast<std::size_t>(kept[k])] = std::sqrt(
        std::max(0.0, covariance(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))));
  }
  const double mean_y = y.mean();
  const double total = (y.array() - mean_y).square().sum();
  fit.r_squared = total > 0.0 ? 1.0 - best_residual / total : 1.0;
  fit.mean_plan_ms = 1000.0 * design->total_time_s / static_cast<double>(design->plans);
  // Unweighted: the counted terms' share of the measured total.
  double counted_s = 0.0;
  for (Eigen::Index r = 0; r < n; ++r) {
    const double weight_root = x(r, 0);  // sqrt(plans) / plans · plans = sqrt(plans)
    double row_s = 0.0;
    for (std::size_t t = 1; t < kCostTerms; ++t) {
      row_s += x(r, static_cast<Eigen::Index>(t)) * fit.seconds[t];
    }
    counted_s += row_s * weight_root;
  }
  fit.explained_share = design->total_time_s > 0.0 ? counted_s / design->total_time_s : 0.0;
  return fit;
}

std::string cost_fit_report(const CostFit& fit, double slowdown) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line,
                "Fit of %zu measured episodes (%lld plans, mean %.3f ms a plan): R^2 = %.4f; "
                "the counted operations explain %.1f %% of the planner's time.\n\n",
                fit.episodes, fit.plans, fit.mean_plan_ms, fit.r_squared,
                100.0 * fit.explained_share);
  out << line;
  out << "| term | seconds each | standard error |\n|---|---:|---:|\n";
  for (std::size_t t = 0; t < kCostTerms; ++t) {
    std::snprintf(line, sizeof line, "| %s | %.4g%s | %.2g |\n", kCostColumns[t], fit.seconds[t],
                  fit.held_at_zero[t] ? " (held at 0)" : "", fit.standard_error[t]);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "\nsimulated_dynamics unit costs (this machine x %g; the per-plan term is not "
                "charged by the counted model):\n",
                slowdown);
  out << line;
  for (std::size_t t = 1; t < kCostTerms; ++t) {
    std::snprintf(line, sizeof line, "  %s: %.4g\n", kCostKeys[t], fit.seconds[t] * slowdown);
    out << line;
  }
  return out.str();
}

}  // namespace aloft::bench
