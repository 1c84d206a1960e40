#pragma once
// The outputs a scene declares (VTK series, trajectory CSV), driven at their cadences by an
// observer of the run. A scene without outputs builds none of this.
#include "base/time_reached.hpp"
#include "io/atomic_file.hpp"
#include "io/trajectory_csv.hpp"
#include "io/vtk_output.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace vdem {

class ForceField; // contact/contact_forces.hpp

// Decides at which steps a cadence writes: every N steps, or at the first step at or past each
// multiple k * every_time of a time interval (k = 0, 1, ...), "at" to the rounding tolerance of
// base/time_reached.hpp (the rule Engine::run applies to end_time, so a run whose end_time is a
// multiple of every_time writes its last step). Never before a multiple, at most one frame per
// step; an interval no longer than the step writes every step.
class OutputSchedule {
public:
  OutputSchedule(Cadence c, double dt) : c_(c), dt_(dt) {}
  bool due(long step, double time) {
    if (c_.every_steps > 0)
      return step % c_.every_steps == 0;
    if (time < next_time_ - time_reached_slack(next_time_, dt_))
      return false;
    // Each step spans dt, so with every_time <= dt each one passes a multiple (and the quotient
    // below could overflow: every_time may be 1e-320).
    if (c_.every_time <= dt_)
      return true;
    // The next multiple this step has not reached, computed rather than counted up to (a loop
    // adding every_time stops moving once every_time is below an ulp of the time). Here
    // every_time > dt, so the quotient is at most the step count and one more interval moves.
    const double reached = std::max(time + time_reached_slack(time, dt_), next_time_);
    double k = std::floor(reached / c_.every_time) + 1.0;
    if (k * c_.every_time <= reached) // the quotient rounded down across a multiple
      k += 1.0;
    next_time_ = k * c_.every_time;
    return true;
  }
  // The schedule's whole state (every_steps needs none): a checkpoint keeps it.
  double next_time() const { return next_time_; }
  void set_next_time(double t) { next_time_ = t; }

private:
  Cadence c_;
  double dt_;
  double next_time_ = 0.0;
};

// Where the outputs stand, for a checkpoint: the schedules, the frames listed, the trajectory's
// length. A run resumed from it writes what the uninterrupted run writes after that step.
struct OutputsState {
  double vtk_next_time = 0.0;
  double csv_next_time = 0.0;
  std::vector<double> vtk_frame_times;
  long long csv_bytes = -1; // -1: no trajectory
};

class SceneOutputs {
public:
  // output_dir, when given, replaces the scene's folders (the file names are kept). With
  // `resume`, continues the outputs of a run that stood there (the .pvd is written again with
  // its frames, the trajectory cut to its length); the initial state is not written again.
  SceneOutputs(const Scene& scene, double dt, const std::optional<std::string>& output_dir,
               const OutputsState* resume = nullptr);
  ~SceneOutputs();
  SceneOutputs(const SceneOutputs&) = delete;
  SceneOutputs& operator=(const SceneOutputs&) = delete;

  // The state to checkpoint; the trajectory's rows so far are flushed to its file first.
  OutputsState state();

  // Writes what is due at this state (the initial state is step 0, always written). `forces`,
  // the run's force field at this state, is asked for the contact network when the scene writes
  // one (outputs.vtk.contacts; std::logic_error without it); nothing else reads it.
  void observe(long step, double time, const Particles& p, const ForceField* forces = nullptr);

  // The particles that left through outlets since the last call (outflow: every one so far, in
  // order, as Engine::outflow() holds them), written to outputs.discharge_csv.
  void observe_outflow(const std::vector<OutflowEvent>& outflow,
                       const std::vector<Outlet>& outlets);

  // An interrupted run's last state: written by each output that has not written this step.
  void write_last(long step, double time, const Particles& p, const ForceField* forces = nullptr);

  // outputs.end_state: the particles as the run leaves them, written once, when it ends or is
  // interrupted (io/end_state.hpp); nothing without it. An end state of an earlier run under its
  // name is removed when the outputs are opened (a file there that is not one is refused), so a
  // run that stops on an instability leaves none rather than a stale one.
  void write_end_state(long step, double time, const Particles& p);

  // Refuses (InputError naming the scene and `key`) a path that is one of the files the scene's
  // outputs write (given output_dir), before any is written.
  static void check_not_an_output(const Scene& scene, const std::optional<std::string>& output_dir,
                                  const std::string& path, const std::string& key);

  // After the last observe: makes sure what was written reached its files (throws naming the
  // file that could not be written).
  void finish();

  const VtkSeriesWriter* vtk() const { return vtk_.get(); }
  const VtkSeriesWriter* contacts() const { return contacts_.get(); }
  std::string describe() const;

private:
  void write_vtk(double time, const Particles& p, const ForceField* forces);
  void write_moving_walls(double time, const Particles& p);

  std::unique_ptr<VtkSeriesWriter> vtk_;
  std::unique_ptr<VtkSeriesWriter> contacts_; // outputs.vtk.contacts: the same frames' network
  ContactNetwork network_;                    // reused from frame to frame
  std::optional<OutputSchedule> vtk_schedule_;
  std::unique_ptr<TrajectoryCsvWriter> csv_;
  std::optional<OutputSchedule> csv_schedule_;
  std::string csv_path_;
  std::unique_ptr<AtomicFile> discharge_; // outputs.discharge_csv
  std::string discharge_path_;
  std::size_t discharged_ = 0; // the outflow events written so far
  // outputs.end_state: opened when the outputs are (a path that cannot be written is found before
  // the run), filled and committed by write_end_state, discarded if the run never gets there.
  std::unique_ptr<AtomicFile> end_state_;
  std::string end_state_path_, source_;
  std::vector<Material> materials_; // the names the end state's material column writes
  PeriodicBox periodic_;            // its positions are wrapped into it
  std::vector<PlaneWall> walls_;
  std::vector<CylinderWall> cylinders_;
  std::vector<TriangleMesh> meshes_;
  bool walls_written_ = false;
  bool walls_move_ = false;                       // some wall has a motion: the walls a series
  std::unique_ptr<VtkSeriesWriter> moving_walls_; // its frames, at the particles' frames' times
  long vtk_step_ = -1, csv_step_ = -1;            // the step each last wrote
};

} // namespace vdem
