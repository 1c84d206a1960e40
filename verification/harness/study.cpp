#include "harness/study.hpp"

#include "io/atomic_file.hpp"

#include "harness/fit.hpp"
#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace vdem::verification {

std::vector<StudySpec> select_studies(const Case& c, const std::string& variant) {
  const std::vector<StudySpec> all = c.studies();
  if (all.empty())
    throw std::invalid_argument(fmt::format("case {} has no work-precision study", c.name()));
  if (variant.empty())
    return all;
  std::string names;
  for (const StudySpec& s : all) {
    if (s.variant == variant)
      return {s};
    names += (names.empty() ? "" : ", ") + s.variant;
  }
  throw std::invalid_argument(
      fmt::format("case {} has no study of variant '{}' (studies: {})", c.name(), variant, names));
}

StudyResult run_study(const Case& c, const StudySpec& spec,
                      const std::vector<std::string>& integrators, int repeats,
                      std::FILE* progress) {
  const std::vector<Point> points = c.points(spec.variant);
  const auto it = std::find_if(points.begin(), points.end(),
                               [&](const Point& p) { return p.label == spec.point; });
  if (it == points.end())
    throw std::invalid_argument(fmt::format("case {}: no point '{}'", c.name(), spec.point));
  StudyResult result;
  const int total = static_cast<int>(integrators.size()) * spec.count;
  int done = 0;
  const auto started = std::chrono::steady_clock::now();
  for (const std::string& integ : integrators) {
    std::vector<double> fit_dt, fit_err;
    for (int i = 0; i < spec.count; ++i) {
      const double f = spec.max_fraction *
                       std::pow(spec.min_fraction / spec.max_fraction, i / double(spec.count - 1));
      if (repeats > 0)
        (void)c.study_run(*it, spec.variant, integ, f); // warm-up
      std::vector<double> walls;
      StudyRun run;
      for (int k = 0; k < std::max(1, repeats); ++k) {
        run = c.study_run(*it, spec.variant, integ, f);
        walls.push_back(run.wall_seconds);
      }
      std::nth_element(walls.begin(), walls.begin() + walls.size() / 2, walls.end());
      run.wall_seconds = walls[walls.size() / 2];
      result.runs.push_back(run);
      if (f <= spec.fit_below * (1 + 1e-12) && run.rms_error > 0) {
        fit_dt.push_back(run.dt);
        fit_err.push_back(run.rms_error);
      }
      ++done;
      if (progress)
        fmt::print(
            progress,
            "[{:>3}/{}] [{}] {:<22} dt = t_c x {:<9.3g} max error {:.3e}  rms {:.3e}  "
            "{:.4f} s; {}\n",
            done, total, spec.variant, integ, f, run.max_error, run.rms_error, run.wall_seconds,
            count_progress(
                done, total,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()));
    }
    // Least-squares slope of log(error) against log(dt).
    result.observed_order[integ] = power_law_exponent(fit_dt, fit_err);
  }
  return result;
}

void write_study_csv(const std::string& path, const Case& c, const StudySpec& spec,
                     const StudyResult& r) {
  AtomicFile f(path); // whole or absent under its name
  f.print("case,variant,point,integrator,fraction_of_collision_time,dt_s,steps,"
          "force_evaluations,max_relative_error,rms_relative_error,wall_seconds_median,"
          "observed_order\n");
  for (const StudyRun& s : r.runs)
    f.print("{},{},{},{},{:.6g},{:.6g},{},{},{:.6g},{:.6g},{:.6g},{:.4f}\n", c.name(), spec.variant,
            spec.point, s.integrator, s.fraction, s.dt, s.steps, s.force_evaluations, s.max_error,
            s.rms_error, s.wall_seconds, r.observed_order.at(s.integrator));
  f.commit();
}

std::vector<OrderVerdict> judge_orders(const StudySpec& spec, const StudyResult& r) {
  std::vector<OrderVerdict> verdicts;
  for (const auto& [name, order] : r.observed_order) {
    OrderVerdict v{name, order, std::nullopt, spec.order_tolerance, false};
    if (const auto e = spec.expected_order.find(name); e != spec.expected_order.end()) {
      v.expected = e->second;
      v.passed = std::abs(order - e->second) <= spec.order_tolerance;
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

} // namespace vdem::verification
