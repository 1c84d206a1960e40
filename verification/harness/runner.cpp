#include "harness/runner.hpp"

#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace vdem::verification {

namespace {

std::string verdict(bool passed) {
  return passed ? "PASS" : "FAIL";
}

void print_checks(const std::vector<Check>& checks, std::FILE* out) {
  for (const Check& k : checks) {
    fmt::print(out, "  [{}] {}: {:.4g} (limit {} {:.4g})", verdict(k.passed()), k.what(),
               k.measured(), k.relation(), k.limit());
    if (!k.note().empty())
      fmt::print(out, "  -- {}", k.note());
    fmt::print(out, "\n");
  }
}

} // namespace

void print_point(const Case& c, const PointResult& r, std::FILE* out) {
  fmt::print(out, "\n{} {}  ({}, dt = {:.4g} s, {} steps, {:.3f} s wall, {:.1f} ns/step)\n",
             c.name(), r.point.label, r.stats.integrator, r.stats.dt, r.stats.steps,
             r.stats.wall_seconds,
             r.stats.steps ? 1e9 * r.stats.wall_seconds / static_cast<double>(r.stats.steps) : 0.0);
  std::vector<std::size_t> width;
  for (const std::string& col : r.table.columns)
    width.push_back(std::max<std::size_t>(col.size(), 12));
  for (std::size_t j = 0; j < r.table.columns.size(); ++j)
    fmt::print(out, "{:>{}} ", r.table.columns[j], width[j]);
  fmt::print(out, "\n");
  for (const auto& row : r.table.rows) {
    for (std::size_t j = 0; j < row.size(); ++j)
      fmt::print(out, "{:>{}.8g} ", row[j], width[j]);
    fmt::print(out, "\n");
  }
  print_checks(r.checks, out);
  fmt::print(out, "  verdict {} {}: {}\n", c.name(), r.point.label, verdict(r.passed()));
}

std::unique_ptr<AtomicFile> open_for_writing(const std::string& path) {
  return std::make_unique<AtomicFile>(path);
}

void write_csv(const std::string& path, const Case& c, const std::string& variant,
               const SweepResult& result) {
  // Points may sweep different keys (a case of explicit points) and tables may differ in their
  // columns: the header is the union of both (keys sorted, columns in order of first appearance),
  // and a point leaves the fields it lacks empty, so that every row has the header's length.
  std::set<std::string> keys;
  std::vector<std::string> columns;
  for (const PointResult& r : result.points) {
    for (const auto& [key, value] : r.point.values)
      keys.insert(key);
    for (const std::string& col : r.table.columns)
      if (std::find(columns.begin(), columns.end(), col) == columns.end())
        columns.push_back(col);
  }
  const auto f = open_for_writing(path);
  f->print("case,variant,point");
  for (const std::string& key : keys)
    f->print(",{}", key);
  for (const std::string& col : columns)
    f->print(",{}", col);
  f->print(",point_verdict\n");
  for (const PointResult& r : result.points) {
    std::vector<std::size_t> at; // the header column of each of this table's columns
    for (const std::string& col : r.table.columns)
      at.push_back(static_cast<std::size_t>(std::find(columns.begin(), columns.end(), col) -
                                            columns.begin()));
    for (const auto& row : r.table.rows) {
      f->print("{},{},{}", c.name(), variant, r.point.label);
      for (const std::string& key : keys) {
        const auto v = r.point.values.find(key);
        if (v == r.point.values.end())
          f->print(",");
        else
          f->print(",{:.10g}", v->second);
      }
      std::vector<std::string> fields(columns.size());
      for (std::size_t j = 0; j < row.size() && j < at.size(); ++j)
        fields[at[j]] = fmt::format("{:.12g}", row[j]);
      for (const std::string& field : fields)
        f->print(",{}", field);
      f->print(",{}\n", verdict(r.passed()));
    }
  }
  f->commit();
}

SweepResult run_case(const Case& c, const RunOptions& options, std::FILE* out) {
  const std::vector<std::string> variants = c.variants();
  const std::string variant = options.variant.empty() ? variants.front() : options.variant;
  if (std::find(variants.begin(), variants.end(), variant) == variants.end())
    throw std::invalid_argument(fmt::format("case {} has no variant '{}'", c.name(), variant));
  std::vector<Point> points = c.points(variant);
  if (options.point) {
    std::erase_if(points, [&](const Point& p) { return p.label != *options.point; });
    if (points.empty())
      throw std::invalid_argument(
          fmt::format("case {} (variant {}) has no point '{}'", c.name(), variant, *options.point));
  }
  fmt::print(out, "{} [{}]: {}\n  source: {}\n  tolerances: {}\n", c.name(), variant,
             c.requirement(), c.source(), c.variant_tolerances(variant));
  SweepResult result;
  const auto started = std::chrono::steady_clock::now();
  for (const Point& p : points) {
    result.points.push_back(c.run(p, variant));
    print_point(c, result.points.back(), out);
    if (options.progress && points.size() > 1) {
      const int done = static_cast<int>(result.points.size()), total = int(points.size());
      std::fflush(out); // the point's table first, when both go to one terminal
      fmt::print(
          options.progress, "[{:>3}/{}] {} {} {}; {}\n", done, total, c.name(), p.label,
          verdict(result.points.back().passed()),
          count_progress(
              done, total,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()));
    }
  }
  if (options.sweep_checks && !options.point) {
    result.sweep_checks = c.sweep_checks(result.points, variant);
    if (!result.sweep_checks.empty()) {
      fmt::print(out, "\nchecks across the sweep:\n");
      print_checks(result.sweep_checks, out);
    }
  }
  int failed = 0;
  for (const PointResult& r : result.points)
    failed += r.passed() ? 0 : 1;
  fmt::print(out, "\n{} [{}]: {} of {} points pass{}; verdict {}\n", c.name(), variant,
             result.points.size() - failed, result.points.size(),
             result.sweep_checks.empty() ? "" : ", with the checks across the sweep",
             verdict(result.passed()));
  if (options.csv_path) {
    write_csv(*options.csv_path, c, variant, result);
    fmt::print(out, "CSV written to {}\n", *options.csv_path);
  }
  return result;
}

} // namespace vdem::verification
