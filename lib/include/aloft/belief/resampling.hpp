// The weight arithmetic of the SIR filters (docs/model.md §4): effective sample size and systematic
// resampling. Free functions on spans owned by the caller; no allocation, no state. Any thread.
#pragma once

#include <cstddef>
#include <span>

namespace aloft {

// Kish's effective sample size (Σ w)² / Σ w², which is 1 / Σ w² for normalised weights. N for
// equal weights, 1 when one particle holds all the weight; 0 for an empty or all-zero span.
double effective_sample_size(std::span<const double> weights);

// Systematic resampling in one O(N + M) pass: writes into `indices` (M of them) the particles hit
// by the points (u0 + j) / M · Σ w, j = 0 … M−1, on the cumulative sum of `weights` (N of them,
// non-negative, not necessarily normalised, with a positive sum). u0 ∈ [0, 1) is the one random
// draw; indices come out sorted. Particle i is picked floor(M w_i / Σ w) or one more times.
void systematic_indices(std::span<const double> weights, double u0, std::span<std::size_t> indices);

}  // namespace aloft
