#pragma once
// The stability map: for each integrator, runs over a grid of (omega0 dt, e_n) classified stable
// or unstable, beside the limit curve of framework/scene/stability.hpp. Written as CSV. The
// entry point of the verification library; implemented in cases/stability/stability_map.cpp.
#include <string>

namespace vdem::verification {

// Writes rows "kind,integrator,e_n,omega0_dt,stable" (kind "run" or "limit"); returns the number
// of runs whose outcome disagrees with the limit curve.
int write_stability_map(const std::string& data_root, const std::string& csv_path);

} // namespace vdem::verification
