#pragma once
// Least-squares fits shared by the harness, the cases and the tests.
#include <vector>

namespace vdem::verification {

// Slope of the least-squares line through (x[i], y[i]); NaN with fewer than two points, with
// lists of different lengths, or when every x is the same.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

// Exponent p of y = c x^p fitted by least squares on (log x, log y): an observed order of
// convergence. NaN as least_squares_slope, or if any value is not > 0.
double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y);

} // namespace vdem::verification
