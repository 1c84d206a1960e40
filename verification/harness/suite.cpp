#include "harness/suite.hpp"

#include "harness/runner.hpp"

#include "io/progress.hpp"

#include <fmt/format.h>

#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace vdem::verification {

std::optional<double> fraction_of_limit(const Check& k) {
  const double m = k.measured(), l = k.limit();
  if (std::isnan(m) || std::isnan(l))
    return std::nan("");
  const std::string rel = k.relation();
  if (!(l > 0.0))
    return std::nullopt;
  if ((rel == "<=" || rel == "<") && m >= 0.0)
    return m / l;
  if (rel == ">=" && m >= 0.0)
    return m > 0.0 ? l / m : std::numeric_limits<double>::infinity();
  return std::nullopt;
}

bool worse(const Check& a, const Check& b) {
  if (a.passed() != b.passed())
    return !a.passed();
  const auto fa = fraction_of_limit(a), fb = fraction_of_limit(b);
  // A ratio that says how far past the limit a failure went ranks below one that says nothing
  // (a NaN, a false fact): those are failures of another kind, not of degree.
  const bool ra = fa && !std::isnan(*fa), rb = fb && !std::isnan(*fb);
  if (ra != rb)
    return a.passed() ? ra : !ra;
  return ra && *fa > *fb;
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
    return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

namespace {

std::string verdict(bool passed) {
  return passed ? "PASS" : "FAIL";
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Job {
  const Case* c;
  std::string variant;
  Point point;
};

std::string job_name(const Case& c, const std::string& variant, const std::string& point) {
  return fmt::format("{} [{}] {}", c.name(), variant, point);
}

SuitePoint run_job(const Job& job) {
  SuitePoint out{job.c, job.variant, {}, 0.0};
  const auto start = std::chrono::steady_clock::now();
  try {
    out.result = job.c->run(job.point, job.variant);
  } catch (const std::exception& e) {
    // A point that throws (an unstable run, a missing file) fails, and the others still run.
    out.result = PointResult{};
    out.result.checks.push_back(is_true("ran to its end", false, e.what()));
  } catch (...) {
    out.result = PointResult{};
    out.result.checks.push_back(is_true("ran to its end", false, "an unknown exception"));
  }
  out.result.point = job.point;
  out.wall_seconds = seconds_since(start);
  return out;
}

// The worst of `checks` if it is worse than `current` (or there is none yet).
void consider(std::optional<WorstCheck>& current, const std::string& where,
              const std::vector<Check>& checks) {
  for (const Check& k : checks)
    if (!current || worse(k, current->check))
      current = WorstCheck{where, k};
}

std::string number(double v) {
  return fmt::format("{:.3g}", v);
}

std::string fraction_text(const Check& k) {
  const auto f = fraction_of_limit(k);
  return f ? number(*f) : "-";
}

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos)
    return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"')
      out += '"';
    out += ch;
  }
  return out + "\"";
}

// The worst check's fields, in the column order of both CSV files.
std::string worst_fields(const std::optional<WorstCheck>& w) {
  if (!w)
    return ",,,,";
  const auto f = fraction_of_limit(w->check);
  return fmt::format("{},{:.17g},{},{:.17g},{}", csv_field(w->check.what()), w->check.measured(),
                     w->check.relation(), w->check.limit(), f ? fmt::format("{:.6g}", *f) : "");
}

} // namespace

SuiteResult run_suite(const Registry& reg, const SuiteOptions& options) {
  if (options.jobs < 1)
    throw std::invalid_argument(fmt::format("--jobs: must be >= 1, got {}", options.jobs));
  std::vector<const Case*> cases;
  for (const std::string& name : options.cases)
    if (!reg.find(name))
      throw std::invalid_argument(fmt::format("--case: unknown case '{}' (see vdem list)", name));
  for (const auto& c : reg.cases())
    if (options.cases.empty() ||
        std::find(options.cases.begin(), options.cases.end(), c->name()) != options.cases.end())
      cases.push_back(c.get());

  SuiteResult result;
  result.jobs = options.jobs;
  std::vector<Job> jobs;
  for (const Case* c : cases)
    for (const std::string& v : c->variants()) {
      SuiteRow row;
      row.case_name = c->name();
      row.variant = v;
      result.rows.push_back(row);
      for (const Point& p : c->points(v))
        jobs.push_back({c, v, p});
    }

  // Each result goes to its job's slot, so the order is the registry's whatever finishes first.
  result.points.resize(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  int done = 0;
  const auto started = std::chrono::steady_clock::now();
  const auto worker = [&] {
    // Every OpenMP region this thread meets runs on this thread alone: with max-active-levels
    // 0 no region may be active (an ICV of this thread's data environment, so nothing else is
    // affected). A point is one job among others; threads of its own would only spin at
    // barriers against them, whatever a scene's `threads:` or OMP_NUM_THREADS asks.
    omp_set_max_active_levels(0);
    for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();) {
      result.points[i] = run_job(jobs[i]);
      if (!options.progress)
        continue;
      const std::lock_guard lock(progress_mutex);
      ++done;
      fmt::print(options.progress, "[{:>3}/{}] {} {}; {}\n", done, jobs.size(),
                 job_name(*jobs[i].c, jobs[i].variant, jobs[i].point.label),
                 verdict(result.points[i].result.passed()),
                 count_progress(done, static_cast<int>(jobs.size()), seconds_since(started)));
      std::fflush(options.progress);
    }
  };
  {
    std::vector<std::jthread> pool;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(options.jobs),
                                                std::max<std::size_t>(jobs.size(), 1));
    for (std::size_t k = 0; k < n; ++k)
      pool.emplace_back(worker);
  } // joined here
  result.elapsed_seconds = seconds_since(started);

  std::size_t at = 0;
  for (SuiteRow& row : result.rows) {
    const Case* c = reg.find(row.case_name);
    std::vector<PointResult> variant_points;
    for (; at < result.points.size() && result.points[at].c == c &&
           result.points[at].variant == row.variant;
         ++at) {
      const SuitePoint& p = result.points[at];
      ++row.points;
      row.points_passed += p.result.passed() ? 1 : 0;
      row.wall_seconds += p.wall_seconds;
      consider(row.worst, p.result.point.label, p.result.checks);
      variant_points.push_back(p.result);
    }
    if (c->has_sweep_checks()) {
      try {
        row.sweep = c->sweep_checks(variant_points, row.variant);
      } catch (const std::exception& e) {
        row.sweep = {is_true("checks across the sweep ran", false, e.what())};
      }
      row.sweep_checks = static_cast<int>(row.sweep.size());
      for (const Check& k : row.sweep)
        row.sweep_passed += k.passed() ? 1 : 0;
      consider(row.worst, "sweep", row.sweep);
    }
  }
  return result;
}

void print_suite(const SuiteResult& r, std::FILE* out) {
  const std::vector<std::string> head = {"case",  "variant",     "points",
                                         "sweep", "worst/limit", "measured",
                                         "limit", "wall s",      "worst check"};
  std::vector<std::vector<std::string>> cells;
  for (const SuiteRow& row : r.rows) {
    std::vector<std::string> line = {
        row.case_name, row.variant, fmt::format("{}/{}", row.points_passed, row.points),
        row.sweep_checks ? fmt::format("{}/{}", row.sweep_passed, row.sweep_checks) : "-"};
    if (row.worst) {
      const Check& k = row.worst->check;
      line.insert(line.end(), {fraction_text(k), number(k.measured()),
                               fmt::format("{} {}", k.relation(), number(k.limit()))});
    } else {
      line.insert(line.end(), {"-", "-", "-"});
    }
    line.push_back(fmt::format("{:.2f}", row.wall_seconds));
    line.push_back(row.worst ? fmt::format("{}: {}", row.worst->where, row.worst->check.what())
                             : "(no checks)");
    cells.push_back(std::move(line));
  }
  std::vector<std::size_t> width(head.size());
  for (std::size_t j = 0; j < head.size(); ++j) {
    width[j] = head[j].size();
    for (const auto& line : cells)
      width[j] = std::max(width[j], line[j].size());
  }
  const auto print_line = [&](const std::vector<std::string>& line) {
    for (std::size_t j = 0; j + 1 < line.size(); ++j)
      fmt::print(out, "{:<{}}  ", line[j], width[j]);
    fmt::print(out, "{}\n", line.back());
  };
  print_line(head);
  for (const auto& line : cells)
    print_line(line);

  int points = 0, passed = 0, sweeps = 0, sweeps_passed = 0, rows_passed = 0;
  double wall = 0.0;
  for (const SuiteRow& row : r.rows) {
    points += row.points;
    passed += row.points_passed;
    wall += row.wall_seconds;
    rows_passed += row.passed() ? 1 : 0;
    if (row.sweep_checks) {
      ++sweeps;
      sweeps_passed += row.sweep_passed == row.sweep_checks ? 1 : 0;
    }
  }
  bool any_failed = false;
  const auto failed_heading = [&] {
    if (!any_failed)
      fmt::print(out, "\nfailed:\n");
    any_failed = true;
  };
  for (const SuitePoint& p : r.points) {
    if (p.result.passed())
      continue;
    failed_heading();
    std::optional<WorstCheck> w;
    consider(w, p.result.point.label, p.result.checks);
    fmt::print(out, "  {}: ", job_name(*p.c, p.variant, p.result.point.label));
    if (w)
      fmt::print(out, "{} = {} (limit {} {}){}\n", w->check.what(), number(w->check.measured()),
                 w->check.relation(), number(w->check.limit()),
                 w->check.note().empty() ? "" : "  -- " + w->check.note());
    else
      fmt::print(out, "no checks\n");
  }
  for (const SuiteRow& row : r.rows)
    for (const Check& k : row.sweep)
      if (!k.passed()) {
        failed_heading();
        fmt::print(out, "  {} [{}] sweep: {} = {} (limit {} {})\n", row.case_name, row.variant,
                   k.what(), number(k.measured()), k.relation(), number(k.limit()));
      }
  fmt::print(out,
             "\n{} of {} points pass, {} of {} case variants, {} of {} sweeps; {} elapsed on {} "
             "job{} (the points' wall times add up to {}); verdict {}\n",
             passed, points, rows_passed, r.rows.size(), sweeps_passed, sweeps,
             format_duration(r.elapsed_seconds), r.jobs, r.jobs == 1 ? "" : "s",
             format_duration(wall), verdict(r.passed()));
}

void write_suite_csv(const std::string& summary_path, const std::string& points_path,
                     const SuiteResult& r) {
  auto f = open_for_writing(summary_path);
  f->print("case,variant,points,points_passed,sweep_checks,sweep_passed,worst_where,"
           "worst_check,worst_measured,worst_relation,worst_limit,worst_fraction_of_limit,"
           "wall_seconds,verdict\n");
  for (const SuiteRow& row : r.rows)
    f->print("{},{},{},{},{},{},{},{},{:.6g},{}\n", csv_field(row.case_name),
             csv_field(row.variant), row.points, row.points_passed, row.sweep_checks,
             row.sweep_passed, row.worst ? csv_field(row.worst->where) : "",
             worst_fields(row.worst), row.wall_seconds, verdict(row.passed()));
  f->commit();

  f = open_for_writing(points_path);
  f->print("case,variant,point,checks,checks_passed,worst_check,worst_measured,"
           "worst_relation,worst_limit,worst_fraction_of_limit,verdict,wall_seconds\n");
  for (const SuitePoint& p : r.points) {
    std::optional<WorstCheck> w;
    consider(w, p.result.point.label, p.result.checks);
    int ok = 0;
    for (const Check& k : p.result.checks)
      ok += k.passed() ? 1 : 0;
    f->print("{},{},{},{},{},{},{},{:.6g}\n", csv_field(p.c->name()), csv_field(p.variant),
             csv_field(p.result.point.label), p.result.checks.size(), ok, worst_fields(w),
             verdict(p.result.passed()), p.wall_seconds);
  }
  f->commit();
}

} // namespace vdem::verification
