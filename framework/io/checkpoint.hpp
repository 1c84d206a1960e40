#pragma once
// Checkpoints: the whole state of a run in an HDF5 file (HDF5's C++ API), from which `vdem run
// --resume` continues so that the result is bit-identical to the uninterrupted run. What is
// saved and why that suffices: doc/architecture.md, "Checkpoints and interruption".
//
// Layout (format version 1): root attributes format = "vdem checkpoint", format_version,
// vdem_version, vdem_commit, scene_file, integrator, step, evaluations, time, dt,
// checkpoint_next_time; group scene_fingerprint (one uint64 attribute per scene key); groups
// particles (n x 3 doubles per array, ids and contact counts as ints), integrator (one n x 3
// array per history array), contact_history/<table> (keys, touching flags, states as n x k
// doubles with the state's type name), outputs (schedules, frame times, trajectory length).
#include "io/scene_outputs.hpp"
#include "scene/scene.hpp"
#include "simulation/engine.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vdem {

inline constexpr int kCheckpointFormatVersion = 1;

// What a checkpoint holds besides what identifies it.
struct CheckpointData {
  EngineState engine;
  OutputsState outputs;
  double checkpoint_next_time = 0.0; // the checkpoint cadence's own schedule
};

// The scene's fingerprint (Scene::fingerprint) with what it resolves to at run time and changes
// the numbers: the step, and the thread count (which orders a few sums).
std::vector<std::pair<std::string, std::uint64_t>> run_fingerprint(const Scene& scene);

// Writes path whole or not at all: to path.part, closed, synced, then renamed. Throws
// std::runtime_error naming the file if any of it fails.
void write_checkpoint(const std::string& path, const Scene& scene, const std::string& integrator,
                      double time, double dt, const CheckpointData& data);

// Reads a checkpoint into `data`, whose engine state must come from an engine composed from
// `scene` (it gives the arrays their sizes). Refuses, with an InputError naming the checkpoint
// and what differs, a file that is not a vdem checkpoint, another format or vdem version, a
// checkpoint of another scene or integrator, or arrays that do not fit.
void read_checkpoint(const std::string& path, const Scene& scene, const std::string& integrator,
                     CheckpointData& data);

} // namespace vdem
