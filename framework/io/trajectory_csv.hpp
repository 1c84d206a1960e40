#pragma once
// A plain-text trajectory: one row per particle per output frame (time, id, position, velocity,
// contacts, and the angular velocity wx, wy, wz in scenes whose particles rotate).
// Written as NAME.part while the run goes on and renamed to NAME when it ends (close(): at the
// end of the run, or when it is interrupted), so a file under NAME is always whole; a crash
// leaves NAME.part, which a resumed run continues from the checkpoint's row.
#include "base/particles.hpp"
#include "io/atomic_file.hpp"

#include <memory>
#include <optional>
#include <string>

namespace vdem {

class TrajectoryCsvWriter {
public:
  // Throws std::runtime_error naming the file if it cannot be created. With resume_at, continues
  // a trajectory written before (NAME.part, else NAME) from its first resume_at bytes, what a
  // checkpoint recorded: rows written after it are dropped; a file shorter than that is refused.
  explicit TrajectoryCsvWriter(const std::string& path,
                               std::optional<long long> resume_at = std::nullopt);
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;

  // Both throw std::runtime_error naming the file when the data cannot be written (a full
  // disk); close() makes sure the last rows reached the file, and gives it its name.
  void write(double time, const Particles& p);
  void close();
  // The rows so far reach the file: its length in bytes (for a checkpoint).
  long long flush();
  const std::string& path() const { return path_; }

private:
  // Written with the first frame, when it is known whether the particles rotate (or at close,
  // without frames); a resumed trajectory has its header already.
  void write_header(bool rotating);
  std::string path_;
  std::unique_ptr<AtomicFile> file_;
  bool header_written_ = false;
};

} // namespace vdem
