#pragma once
// A plain-text trajectory: one row per particle per output frame (time, id, position, velocity,
// contacts, and the angular velocity wx, wy, wz in scenes whose particles rotate).
#include "base/particles.hpp"

#include <cstdio>
#include <string>

namespace vdem {

class TrajectoryCsvWriter {
public:
  // Throws std::runtime_error naming the file if it cannot be created.
  explicit TrajectoryCsvWriter(const std::string& path);
  ~TrajectoryCsvWriter();
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;

  // Both throw std::runtime_error naming the file when the data cannot be written (a full
  // disk); close() makes sure the last rows reached the file, which the destructor cannot say.
  // The header is written with the first frame, when it is known whether the particles rotate
  // (or by close() if no frame came).
  void write(double time, const Particles& p);
  void close();

private:
  void write_header(bool rotating);
  std::string path_;
  std::FILE* file_ = nullptr;
  bool header_written_ = false;
};

} // namespace vdem
