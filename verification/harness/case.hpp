#pragma once
// What a verification case is: a named requirement with its source, a sweep of parameter points,
// and for each point observables set against analytic references, with checks that give a
// verdict. Cases drive the framework only through its public API.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace vdem::verification {

// The keys of one case's YAML file, and which of them have been read. Every leaf key (a number,
// a string, a list) is declared when the file is loaded and marked when the harness or the case
// reads it; a key nobody reads is an input error (CaseConfig::require_all_read, audit_case).
// Marking is locked: `vdem verify --all` prepares points of one case on several threads.
class KeyLog {
public:
  explicit KeyLog(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  void declare(const std::string& key, int line) { declared_.emplace_back(key, line); }
  void mark(const std::string& key) {
    const std::lock_guard lock(mutex_);
    read_.insert(key);
  }
  bool was_read(const std::string& key) const {
    const std::lock_guard lock(mutex_);
    return read_.count(key) > 0;
  }
  // Declared keys never marked, in file order, with their line (0-based, -1 if unknown).
  std::vector<std::pair<std::string, int>> unread() const;
  // Throws the InputError "FILE:LINE: KEY: never read by the case" of the first unread key.
  void require_all_read() const;

private:
  std::string file_;
  std::vector<std::pair<std::string, int>> declared_;
  std::set<std::string> read_;
  mutable std::mutex mutex_;
};

struct Point {
  std::string label;                          // e.g. "kn5e5.en0.9": the CTest name suffix
  std::map<std::string, double> values;       // the swept parameters
  std::map<std::string, std::string> options; // named choices (a law, a scheme)
  // Where its values come from in the case's YAML ("points[2]", or "sweep" for a sweep's
  // points), and the log that value() and option() mark them in (none: not tracked).
  std::string origin;
  std::shared_ptr<KeyLog> log;

  // The value or option of that name, marked as read; an InputError naming the key if absent.
  double value(const std::string& name) const;
  const std::string& option(const std::string& name) const;
  bool has(const std::string& name) const { return values.count(name) || options.count(name); }
};

// One comparison of a measured value with its limit. Whether it passed is derived from the two
// by the function that made it (at_most, at_least, below, within, is_true), never set by hand;
// a NaN measured value or limit fails every kind of check.
class Check {
public:
  const std::string& what() const { return what_; }  // what is compared, in words
  double measured() const { return measured_; }      // the observed quantity (or |difference|)
  double limit() const { return limit_; }            // the bound it must stay within
  const char* relation() const { return relation_; } // "<=", ">=", "<", or "==" (is_true)
  bool passed() const { return passed_; }
  const std::string& note() const { return note_; } // where the limit comes from

  friend Check at_most(std::string what, double measured, double limit, std::string note);
  friend Check at_least(std::string what, double measured, double limit, std::string note);
  friend Check below(std::string what, double measured, double limit, std::string note);
  friend Check within(std::string what, double measured, double reference, double tolerance,
                      std::string note);
  friend Check is_true(std::string what, bool fact, std::string note);

private:
  Check(std::string what, double measured, double limit, const char* relation, bool passed,
        std::string note)
      : what_(std::move(what)), measured_(measured), limit_(limit), relation_(relation),
        passed_(passed), note_(std::move(note)) {}
  std::string what_;
  double measured_, limit_;
  const char* relation_;
  bool passed_;
  std::string note_;
};

// measured <= limit.
Check at_most(std::string what, double measured, double limit, std::string note = {});
// measured >= limit.
Check at_least(std::string what, double measured, double limit, std::string note = {});
// measured < limit (strictly: "must shrink").
Check below(std::string what, double measured, double limit, std::string note = {});
// |measured - reference| <= tolerance; the check's measured value is |measured - reference|.
Check within(std::string what, double measured, double reference, double tolerance,
             std::string note = {});
// A fact that holds or not: measured 1 or 0, limit 1.
Check is_true(std::string what, bool fact, std::string note = {});

// A table of numbers with named columns, printed on the terminal and written as CSV.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// The columns of a table that compares quantities one per row: a quantity id (each case's
// README lists its ids), its simulated and reference values, and their difference.
inline std::vector<std::string> comparison_columns() {
  return {"quantity", "simulated", "reference", "difference"};
}

// Appends rows to such a table: rows(id, simulated, reference).
struct ComparisonRows {
  Table& table;
  void operator()(double id, double simulated, double reference) const {
    table.rows.push_back({id, simulated, reference, simulated - reference});
  }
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
      if (!c.passed())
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
      if (!c.passed())
        return false;
    return !points.empty();
  }
};

// How a case's study is run and what it must show.
struct StudySpec {
  std::string variant = "default"; // whose settings the runs take (its integrator and step aside)
  std::string point;               // the parameter point studied
  double max_fraction = 0.1, min_fraction = 5e-4;
  int count = 12;                               // steps, log-spaced between the two
  double fit_below = 0.02;                      // the order is fitted on fractions at or below this
  std::map<std::string, double> expected_order; // by integrator
  double order_tolerance = 0.3;                 // |observed - expected|
  std::string why;                              // the reason for the expected order
};

// One run of a work-precision study: an integrator at a step, its error and its cost.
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

// The run of one point, prepared: everything it reads from the case's YAML has been read.
using PointRun = std::function<PointResult()>;

class Case {
public:
  virtual ~Case() = default;
  virtual std::string name() const = 0;
  virtual std::string requirement() const = 0; // one sentence: "The ... shall ..."
  virtual std::string source() const = 0;      // document and section
  virtual std::string tolerances() const = 0;  // stated limits and where they come from
  // The limits one variant checks against; all of them unless a case knows better.
  virtual std::string variant_tolerances(const std::string& /*variant*/) const {
    return tolerances();
  }
  // Named ways of running the case; the first is the default.
  virtual std::vector<std::string> variants() const { return {"default"}; }
  virtual std::vector<Point> points(const std::string& variant) const = 0;
  // Reads all that a run of this point needs from the case's YAML (settings, limits, reference
  // files' names) and builds its scene, without running; the returned function runs it. The
  // audit (audit_case) prepares every point of every variant and then asks check_keys_read, so a
  // key only a run would read must be read here.
  virtual PointRun prepare(const Point& point, const std::string& variant) const = 0;
  PointResult run(const Point& point, const std::string& variant) const {
    return prepare(point, variant)();
  }
  // Throws an InputError naming the file and the first key of its YAML that nothing has read.
  virtual void check_keys_read() const {}
  // CTest labels of its tests: verification cases check analytic values; stability cases
  // (label stability) check that a hard setting stays bounded or is detected.
  virtual std::vector<std::string> labels() const { return {"verification"}; }
  // Work-precision studies, at most one per variant: a case that has them runs one point of a
  // variant with a given integrator and step (a fraction of its collision time) and reports
  // error and cost.
  virtual std::vector<StudySpec> studies() const { return {}; }
  bool supports_study() const { return !studies().empty(); }
  virtual StudyRun study_run(const Point& /*point*/, const std::string& /*variant*/,
                             const std::string& /*integrator*/, double /*fraction*/) const {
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
