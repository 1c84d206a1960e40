#pragma once
// The end state of a run as a particle file (outputs.end_state): the particles as the run leaves
// them, in the format `particles: {file, columns}` reads (io/scene_yaml.cpp), so a settled bed
// is the start of the next scene. Every number is written as the shortest text that reads back
// to the same double, so a scene that reads the file starts from exactly this state.
//
// What the file holds: position, radius, velocity, the spin where the particles rotate, the
// material by name and whether the particle is fixed, one line each in the particles' order
// (those that left through outlets are gone). What it does not: the contact history (tangential
// springs, rolling springs), an integrator's past steps (Adams-Bashforth), the periodic image
// counts (each position is written wrapped into the box, where the engine may have let it stand
// up to half a skin outside since its last list rebuild) and the particle ids (a scene
// that reads the file numbers them from 0 in its order), nor the time: the scene that reads it
// starts at t = 0, its moving walls at their t = 0 poses. Nor velocity Verlet's last
// accelerations, which were evaluated at the half-kicked velocities: the scene that reads the
// file evaluates them at the written ones, so where dashpots act its first step differs (by
// rounding-sized to dt-sized amounts). A frictionless symplectic Euler run without periodic axes
// or moving walls goes on from it to the bit (with periodic axes, a wrap at another step rounds
// a position otherwise). A run that must go on exactly as if never stopped takes a checkpoint
// (io/checkpoint.hpp).
//
// Spin columns are written where the particles rotate; a scene without a tangential law refuses
// a spin, so a bed settled with friction starts a frictionless scene once they are cut
// (`cut -d' ' -f1-7,11-`, and the columns named without wx wy wz).
#include "base/particles.hpp"
#include "io/atomic_file.hpp"
#include "neighbor/periodic_box.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace vdem {

// How an end state's first line begins: an existing file is replaced only if it is one.
inline constexpr const char* kEndStateFirstLine = "# vdem end state of ";

// The columns written for these particles, in order: x y z r vx vy vz [wx wy wz] material fixed.
std::vector<std::string> end_state_columns(const Particles& p);

// Whether a material name can be a word of a particle file (no spaces, tabs, line breaks,
// commas or '#', which the reader splits words at, and no NUL; not empty, at most 256
// characters, so that a line stays within the reader's bound).
bool writable_material_name(const std::string& name);

// Writes the end state to `f` (the caller commits it: io/atomic_file.hpp); throws
// std::runtime_error naming the file if it cannot be written. `source` (the scene file), `time`
// and `step` go into its header; `materials` are the scene's, which the particles' material
// indices name; `periodic` its box. With no particle left (all through outlets) it is the
// header alone, which says that no scene can start from it.
void write_end_state(AtomicFile& f, const std::string& source,
                     const std::vector<Material>& materials, const PeriodicBox& periodic, long step,
                     double time, const Particles& p);

} // namespace vdem
