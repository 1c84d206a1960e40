#pragma once
// What a verification case is: a named requirement with its source, a sweep of parameter points,
// and for each point observables set against analytic references, with checks that give a
// verdict. Cases drive the framework only through its public API.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vdem::verification {

struct Point {
  std::string label;                          // e.g. "kn5e5.en0.9": the CTest name suffix
  std::map<std::string, double> values;       // the swept parameters
  std::map<std::string, std::string> options; // named choices (a law, a scheme)
};

struct Check {
  std::string what;    // what is compared, in words
  double measured = 0; // the observed quantity
  double limit = 0;    // the bound it must stay within
  bool passed = false;
  std::string note; // where the limit comes from, or why a check does not apply
};

// A table of numbers with named columns, printed on the terminal and written as CSV.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct RunStats {
  double dt = 0;           // s
  long steps = 0;          // time steps taken
  double wall_seconds = 0; // wall time of the simulation
  std::string integrator;
  long force_evaluations = 0;
};

struct PointResult {
  Point point;
  Table table;
  std::vector<Check> checks;
  RunStats stats;
  bool passed() const {
    for (const Check& c : checks)
      if (!c.passed)
        return false;
    return !checks.empty();
  }
};

struct SweepResult {
  std::vector<PointResult> points;
  std::vector<Check> sweep_checks; // checks across points (trends)
  bool passed() const {
    for (const PointResult& p : points)
      if (!p.passed())
        return false;
    for (const Check& c : sweep_checks)
      if (!c.passed)
        return false;
    return !points.empty();
  }
};

// One run of a work-precision study: an integrator at a step, its error and its cost.
// How a case's study is run and what it must show.
struct StudySpec {
  std::string point; // the parameter point studied
  double max_fraction = 0.1, min_fraction = 5e-4;
  int count = 12;                               // steps, log-spaced between the two
  double fit_below = 0.02;                      // the order is fitted on fractions at or below this
  std::map<std::string, double> expected_order; // by integrator
  double order_tolerance = 0.3;                 // |observed - expected|
  std::string why;                              // the reason for the expected order
};

struct StudyRun {
  std::string integrator;
  double fraction = 0; // dt over the collision time the case's rule uses
  double dt = 0;       // s
  long steps = 0;
  long force_evaluations = 0;
  double max_error = 0; // max relative error of the observables against the analytic reference
  double rms_error = 0;
  double wall_seconds = 0;
};

class Case {
public:
  virtual ~Case() = default;
  virtual std::string name() const = 0;
  virtual std::string requirement() const = 0; // one sentence: "The ... shall ..."
  virtual std::string source() const = 0;      // document and section
  virtual std::string tolerances() const = 0;  // stated limits and where they come from
  // Named ways of running the case; the first is the default.
  virtual std::vector<std::string> variants() const { return {"default"}; }
  virtual std::vector<Point> points(const std::string& variant) const = 0;
  virtual PointResult run(const Point& point, const std::string& variant) const = 0;
  // CTest labels of its tests: verification cases check analytic values; stability cases
  // (label stability) check that a hard setting stays bounded or is detected.
  virtual std::vector<std::string> labels() const { return {"verification"}; }
  // Work-precision studies: a case that supports them runs one point with a given integrator and
  // step (a fraction of its collision time) and reports error and cost.
  virtual bool supports_study() const { return false; }
  virtual StudySpec study_spec() const { return {}; }
  virtual StudyRun study_run(const Point& /*point*/, const std::string& /*integrator*/,
                             double /*fraction*/) const {
    return {};
  }
  // Whether sweep_checks has anything to say (a CTest test CASE.sweep runs it).
  virtual bool has_sweep_checks() const { return false; }
  // Checks across a whole sweep (for example a trend over a parameter); none by default.
  virtual std::vector<Check> sweep_checks(const std::vector<PointResult>& /*results*/,
                                          const std::string& /*variant*/) const {
    return {};
  }
};

} // namespace vdem::verification
