#pragma once
// A plain-text trajectory: one row per particle per output frame (time, id, position, velocity).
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

  void write(double time, const Particles& p);

private:
  std::FILE* file_ = nullptr;
};

} // namespace vdem
