#pragma once
// Runs the points of a case and reports them: a readable table per point on a stream, the same
// numbers as CSV, and a verdict line per check.
#include "harness/case.hpp"

#include "io/atomic_file.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace vdem::verification {

struct RunOptions {
  std::string variant;                 // empty: the case's default
  std::optional<std::string> point;    // only this point label
  std::optional<std::string> csv_path; // write every row of every point here
  bool sweep_checks = true;            // run the checks across points (needs the whole sweep)
  std::FILE* progress = nullptr;       // a line per point done (of several) with the time left
};

// Throws std::invalid_argument for an unknown variant or point label.
SweepResult run_case(const Case& c, const RunOptions& options, std::FILE* out);

void print_point(const Case& c, const PointResult& r, std::FILE* out);
// Creates the file's folder and opens it to be written whole or not at all (io/atomic_file.hpp:
// commit() gives it its name); a std::runtime_error naming the file if it cannot.
std::unique_ptr<AtomicFile> open_for_writing(const std::string& path);
void write_csv(const std::string& path, const Case& c, const std::string& variant,
               const SweepResult& result);

} // namespace vdem::verification
