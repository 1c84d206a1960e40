// vdem verify --all (harness/suite.hpp): which check is the worst of a case, the points run once
// each in registry order whatever the number of jobs, each on one thread, and a failed point or
// sweep check failing the suite and being listed. The cases here are test-only, so the real
// suite is never changed to make something fail.
#include "harness/runner.hpp"
#include "harness/suite.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

using namespace vdem::verification;

namespace {

using RunFn = std::function<PointResult(const Point&, const std::string&)>;

// A case of labelled points whose run is a given function.
class TestCase final : public Case {
public:
  TestCase(std::string name, std::vector<std::string> variants, std::vector<std::string> labels,
           RunFn run, std::vector<Check> sweep = {})
      : name_(std::move(name)), variants_(std::move(variants)), run_(std::move(run)),
        sweep_(std::move(sweep)) {
    for (std::size_t i = 0; i < labels.size(); ++i) {
      Point p;
      p.label = labels[i];
      p.values["i"] = static_cast<double>(i);
      points_.push_back(p);
    }
  }
  std::string name() const override { return name_; }
  std::string requirement() const override { return "r"; }
  std::string source() const override { return "s"; }
  std::string tolerances() const override { return "t"; }
  std::vector<std::string> variants() const override { return variants_; }
  std::vector<Point> points(const std::string&) const override { return points_; }
  PointRun prepare(const Point& p, const std::string& v) const override {
    return [this, p, v] { return run_(p, v); };
  }
  bool has_sweep_checks() const override { return !sweep_.empty(); }
  std::vector<Check> sweep_checks(const std::vector<PointResult>&,
                                  const std::string&) const override {
    return sweep_;
  }

private:
  std::string name_;
  std::vector<std::string> variants_;
  std::vector<Point> points_;
  RunFn run_;
  std::vector<Check> sweep_;
};

PointResult with_checks(std::vector<Check> checks) {
  PointResult r;
  r.checks = std::move(checks);
  return r;
}

// What print_suite writes, as a string.
std::string printed(const SuiteResult& r) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&buffer, &size);
  print_suite(r, f);
  std::fclose(f);
  std::string out(buffer, size);
  std::free(buffer);
  return out;
}

int threads_of_a_two_thread_region() {
  int n = 0;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    n = omp_get_num_threads();
  }
  return n;
}

} // namespace

TEST(Suite, FractionOfLimitReadsEachKindOfCheck) {
  EXPECT_EQ(*fraction_of_limit(at_most("x", 0.5, 2.0)), 0.25);
  EXPECT_NEAR(*fraction_of_limit(within("x", 1.1, 1.0, 0.2)), 0.5, 1e-12);
  EXPECT_EQ(*fraction_of_limit(below("x", 3.0, 2.0)), 1.5);
  EXPECT_EQ(*fraction_of_limit(at_least("x", 4.0, 2.0)), 0.5); // limit / measured
  EXPECT_TRUE(std::isinf(*fraction_of_limit(at_least("x", 0.0, 2.0))));
  EXPECT_TRUE(std::isnan(*fraction_of_limit(at_most("x", std::nan(""), 1.0))));
  EXPECT_TRUE(std::isnan(*fraction_of_limit(at_least("x", 1.0, std::nan("")))));
  // No ratio says anything here: a fact, a limit that is not positive, a negative value.
  EXPECT_FALSE(fraction_of_limit(is_true("x", true)));
  EXPECT_FALSE(fraction_of_limit(is_true("x", false)));
  EXPECT_FALSE(fraction_of_limit(at_most("x", 1.0, 0.0)));
  EXPECT_FALSE(fraction_of_limit(at_most("x", -1.0, 2.0)));
}

TEST(Suite, WorstCheckFailsFirstThenNearestItsLimit) {
  // From worst to best.
  const std::vector<Check> ranked = {
      is_true("false fact", false), at_most("NaN", std::nan(""), 1.0),
      at_most("3x over", 3.0, 1.0), below("at the limit", 1.0, 1.0),
      at_least("0.99", 1.0, 0.99),  at_most("0.1", 0.1, 1.0),
      is_true("true fact", true),
  };
  for (std::size_t i = 0; i < ranked.size(); ++i)
    for (std::size_t j = 0; j < ranked.size(); ++j)
      EXPECT_EQ(worse(ranked[i], ranked[j]), i < j && !(i == 0 && j == 1) && !(i == 1 && j == 0))
          << ranked[i].what() << " vs " << ranked[j].what();
}

TEST(Suite, RunsEveryPointOnceInRegistryOrderWhateverTheJobs) {
  std::mutex m;
  std::map<std::string, int> runs;
  const RunFn run = [&](const Point& p, const std::string& v) {
    {
      const std::lock_guard lock(m);
      ++runs[v + "/" + p.label];
    }
    const double i = p.value("i");
    return with_checks({at_most("i over 10", i + (v == "fine" ? 0.5 : 0.0), 10.0)});
  };
  Registry reg;
  reg.add(std::make_unique<TestCase>("A", std::vector<std::string>{"default", "fine"},
                                     std::vector<std::string>{"a0", "a1", "a2"}, run));
  reg.add(std::make_unique<TestCase>("B", std::vector<std::string>{"default"},
                                     std::vector<std::string>{"b0", "b1", "b2", "b3", "b4"}, run));
  const std::vector<std::string> order = {"a0", "a1", "a2", "a0", "a1", "a2",
                                          "b0", "b1", "b2", "b3", "b4"};
  std::vector<double> first;
  for (int jobs : {1, 3, 8}) {
    runs.clear();
    const SuiteResult r = run_suite(reg, {{}, jobs, nullptr});
    ASSERT_EQ(r.points.size(), order.size());
    std::vector<double> measured;
    for (std::size_t i = 0; i < order.size(); ++i) {
      EXPECT_EQ(r.points[i].result.point.label, order[i]) << jobs << " jobs";
      measured.push_back(r.points[i].result.checks.at(0).measured());
    }
    if (first.empty())
      first = measured;
    EXPECT_EQ(measured, first) << jobs << " jobs";
    EXPECT_EQ(runs.size(), 11u); // A default, A fine, B: each point once
    for (const auto& [key, n] : runs)
      EXPECT_EQ(n, 1) << key;
    ASSERT_EQ(r.rows.size(), 3u);
    EXPECT_EQ(r.rows[1].case_name, "A");
    EXPECT_EQ(r.rows[1].variant, "fine");
    EXPECT_EQ(r.rows[1].points, 3);
    EXPECT_EQ(r.rows[1].points_passed, 3);
    ASSERT_TRUE(r.rows[2].worst);
    EXPECT_EQ(r.rows[2].worst->where, "b4"); // 4/10, the nearest its limit
    EXPECT_TRUE(r.passed());
  }
  const SuiteResult only_b = run_suite(reg, {{"B"}, 2, nullptr});
  ASSERT_EQ(only_b.rows.size(), 1u);
  EXPECT_EQ(only_b.rows[0].case_name, "B");
  EXPECT_THROW(run_suite(reg, {{"C"}, 1, nullptr}), std::invalid_argument);
  EXPECT_THROW(run_suite(reg, {{}, 0, nullptr}), std::invalid_argument);
}

TEST(Suite, EachPointRunsOnOneThread) {
  // Outside the suite the region gets its two threads, so the check below could fail.
  ASSERT_EQ(threads_of_a_two_thread_region(), 2);
  const RunFn run = [](const Point&, const std::string&) {
    return with_checks(
        {at_most("threads in a num_threads(2) region", threads_of_a_two_thread_region(), 1.0)});
  };
  Registry reg;
  reg.add(std::make_unique<TestCase>("T", std::vector<std::string>{"default"},
                                     std::vector<std::string>{"p0", "p1", "p2", "p3"}, run));
  for (int jobs : {1, 2}) {
    const SuiteResult r = run_suite(reg, {{}, jobs, nullptr});
    for (const SuitePoint& p : r.points)
      EXPECT_EQ(p.result.checks.at(0).measured(), 1.0) << jobs << " jobs";
    EXPECT_TRUE(r.passed());
  }
  EXPECT_EQ(threads_of_a_two_thread_region(), 2); // the limit stayed with the suite's workers
}

TEST(Suite, AFailedPointOrSweepCheckFailsTheSuiteAndIsListed) {
  const RunFn run = [](const Point& p, const std::string&) {
    if (p.label == "c")
      throw std::runtime_error("boom");
    return with_checks({at_most("error, in %", p.label == "b" ? 2.0 : 0.5, 1.0)});
  };
  Registry reg;
  reg.add(std::make_unique<TestCase>("T", std::vector<std::string>{"default"},
                                     std::vector<std::string>{"a", "b", "c"}, run));
  reg.add(std::make_unique<TestCase>(
      "S", std::vector<std::string>{"default"}, std::vector<std::string>{"a"}, run,
      std::vector<Check>{below("peak ratio, must shrink", 1.5, 1.0)}));
  reg.add(std::make_unique<TestCase>("P", std::vector<std::string>{"default"},
                                     std::vector<std::string>{"a"}, run));
  const SuiteResult r = run_suite(reg, {{}, 2, nullptr});
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[0].points_passed, 1);
  ASSERT_TRUE(r.rows[0].worst);
  EXPECT_EQ(r.rows[0].worst->where, "c"); // a point that threw, before b's 2x over its limit
  EXPECT_EQ(r.rows[0].worst->check.note(), "boom");
  EXPECT_EQ(r.rows[1].points_passed, 1);
  EXPECT_EQ(r.rows[1].sweep_checks, 1);
  EXPECT_EQ(r.rows[1].sweep_passed, 0);
  EXPECT_FALSE(r.rows[1].passed());
  EXPECT_EQ(r.rows[1].worst->where, "sweep");
  EXPECT_TRUE(r.rows[2].passed());

  const std::string text = printed(r);
  EXPECT_NE(text.find("failed:\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  T [default] b: error, in % = 2 (limit <= 1)"), std::string::npos) << text;
  EXPECT_NE(text.find("  T [default] c: ran to its end = 0 (limit == 1)  -- boom"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  S [default] sweep: peak ratio, must shrink = 1.5 (limit < 1)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("3 of 5 points pass, 1 of 3 case variants, 0 of 1 sweeps"), std::string::npos)
      << text;
  EXPECT_NE(text.find("verdict FAIL"), std::string::npos) << text;
  EXPECT_EQ(text.find("P [default] a:"), std::string::npos) << text; // passed: not listed

  // The CSV files: a row per case variant and per point; a comma in a name is quoted.
  const auto dir = std::filesystem::temp_directory_path() / "vdem_test_suite";
  write_suite_csv((dir / "summary.csv").string(), (dir / "points.csv").string(), r);
  std::ifstream summary(dir / "summary.csv"), points(dir / "points.csv");
  std::string line;
  std::vector<std::string> rows, point_rows;
  while (std::getline(summary, line))
    rows.push_back(line);
  while (std::getline(points, line))
    point_rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].rfind("T,default,3,1,0,0,c,ran to its end,0,==,1,,", 0), 0u) << rows[1];
  EXPECT_NE(rows[2].find(",sweep,\"peak ratio, must shrink\",1.5,<,1,1.5,"), std::string::npos)
      << rows[2];
  EXPECT_NE(rows[1].find(",FAIL"), std::string::npos);
  EXPECT_NE(rows[3].find(",PASS"), std::string::npos);
  ASSERT_EQ(point_rows.size(), 6u);
  EXPECT_EQ(point_rows[2].rfind("T,default,b,1,0,\"error, in %\",2,<=,1,2,FAIL,", 0), 0u)
      << point_rows[2];
}

// A case of explicit points that sweep different keys, with tables of different columns (as
// ROLLING's): every row of its CSV has the header's fields, each value under its own name, and a
// point leaves the keys and columns it lacks empty.
TEST(Suite, ACaseCsvKeepsEveryValueUnderItsOwnColumnWhenPointsDiffer) {
  const TestCase c("C", {"default"}, {},
                   [](const Point&, const std::string&) { return PointResult{}; });
  SweepResult result;
  PointResult a;
  a.point.label = "a";
  a.point.values = {{"mu_r", 0.1}, {"theta", 30.0}};
  a.table = {{"t", "omega"}, {{0.5, 2.0}, {1.0, 1.5}}};
  a.checks.push_back(at_most("err", 0.0, 1.0));
  PointResult b;
  b.point.label = "b";
  b.point.values = {{"omega0", 7.0}};
  b.table = {{"t", "x"}, {{0.25, 3.0}}};
  b.checks.push_back(at_most("err", 2.0, 1.0));
  result.points = {a, b};
  const auto dir = std::filesystem::temp_directory_path() / "vdem_test_suite";
  const std::string path = (dir / "mixed_points.csv").string();
  write_csv(path, c, "default", result);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "case,variant,point,mu_r,omega0,theta,t,omega,x,point_verdict");
  EXPECT_EQ(lines[1], "C,default,a,0.1,,30,0.5,2,,PASS");
  EXPECT_EQ(lines[2], "C,default,a,0.1,,30,1,1.5,,PASS");
  EXPECT_EQ(lines[3], "C,default,b,,7,,0.25,,3,FAIL");
}
