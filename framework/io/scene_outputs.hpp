#pragma once
// The outputs a scene declares (VTK series, trajectory CSV), driven at their cadences by an
// observer of the run. A scene without outputs builds none of this.
#include "io/trajectory_csv.hpp"
#include "io/vtk_output.hpp"
#include "scene/scene.hpp"

#include <memory>
#include <optional>
#include <string>

namespace vdem {

// Decides at which steps a cadence writes: every N steps, or at the first step at or past each
// multiple of a time interval.
class OutputSchedule {
public:
  OutputSchedule(Cadence c, double dt) : c_(c), dt_(dt) {}
  bool due(long step, double time) {
    if (c_.every_steps > 0)
      return step % c_.every_steps == 0;
    if (time + 0.5 * dt_ < next_time_)
      return false;
    while (next_time_ <= time + 0.5 * dt_)
      next_time_ += c_.every_time;
    return true;
  }

private:
  Cadence c_;
  double dt_;
  double next_time_ = 0.0;
};

class SceneOutputs {
public:
  // output_dir, when given, replaces the scene's folders (the file names are kept).
  SceneOutputs(const Scene& scene, double dt, const std::optional<std::string>& output_dir);

  // Writes what is due at this state (the initial state is step 0, always written).
  void observe(long step, double time, const Particles& p);

  const VtkSeriesWriter* vtk() const { return vtk_.get(); }
  std::string describe() const;

private:
  std::unique_ptr<VtkSeriesWriter> vtk_;
  std::optional<OutputSchedule> vtk_schedule_;
  std::unique_ptr<TrajectoryCsvWriter> csv_;
  std::optional<OutputSchedule> csv_schedule_;
  std::string csv_path_;
  std::vector<PlaneWall> walls_;
  bool walls_written_ = false;
};

} // namespace vdem
