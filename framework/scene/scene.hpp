#pragma once
// A scene is plain data: what to simulate, as declared in a scene file. It knows nothing of
// stepping; simulation/simulation.hpp composes a Simulation from it, and scene/properties.hpp
// derives what follows from it (particles, the time step, the search).
#include "base/particles.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "forces/uniform_gas.hpp"
#include "integrators/integrators.hpp"
#include "neighbor/neighbor_search.hpp"
#include "walls/cylinder.hpp"
#include "walls/outlet.hpp"
#include "walls/plane.hpp"
#include "walls/triangle_mesh.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vdem {

struct Material {
  std::string name;
  double density = 0.0;        // kg/m^3
  double youngs_modulus = 0.0; // Pa; needed by Hertz
  double poisson_ratio = 0.0;  // needed by Hertz
  // The material's own contact parameters, for contacts of two bodies of this material; unset:
  // the scene's contact.k_n / contact.e_n. Pairs of two materials mix them (ContactSpec).
  std::optional<double> k_n = std::nullopt; // N/m, linear spring-dashpot only
  std::optional<double> e_n = std::nullopt;
};

enum class NormalLaw { LinearSpringDashpot, Hertz };

// How a parameter of two different materials follows from each one's own value.
enum class MixingRule { Arithmetic, Geometric, Harmonic }; // (a+b)/2, sqrt(ab), 2ab/(a+b)

// Parameters set for one pair of materials, overriding the mixing rule; b = kWallMaterial is the
// contact of material a with the walls.
inline constexpr int kWallMaterial = -1;
struct MaterialPairSpec {
  int a = 0, b = 0;
  std::optional<double> k_n = std::nullopt; // N/m
  std::optional<double> e_n = std::nullopt;
};

// The tangential law and its parameters (contact/tangential.hpp). None: frictionless contacts,
// no rotation, no history. Linear: a spring k_t (absolute, or k_t_ratio x k_n as MFIX's KT_FAC)
// and a dashpot eta_t = damping x eta_n (MFIX's DES_ETAT_FAC), for the linear normal law.
// Mindlin: k_t = 8 G* sqrt(R* delta) from the materials, damped by the Hertz law's restitution
// rule, for Hertz. Both capped by Coulomb friction, friction_wall against walls.
enum class TangentialLaw { None, Linear, Mindlin };
struct TangentialSpec {
  TangentialLaw law = TangentialLaw::None;
  double k_t = std::numeric_limits<double>::quiet_NaN();       // N/m; or
  double k_t_ratio = std::numeric_limits<double>::quiet_NaN(); // k_t / k_n
  double damping = 0.0;                                        // eta_t / eta_n (linear)
  double friction = 0.0;                                       // mu, particle-particle
  double friction_wall =
      std::numeric_limits<double>::quiet_NaN(); // mu, particle-wall; NaN: friction
  double wall_friction() const { return std::isnan(friction_wall) ? friction : friction_wall; }
};

// Rolling resistance (contact/tangential.hpp, RollingResistance): none, or Ai et al.'s model A
// (constant_torque) or C (epsd), with the rolling friction coefficient mu_r (friction_wall
// against walls; NaN: friction) and, for epsd, the dashpot as a fraction of its critical value.
enum class RollingLaw { None, ConstantTorque, Epsd };
struct RollingSpec {
  RollingLaw law = RollingLaw::None;
  double friction = 0.0;
  double friction_wall = std::numeric_limits<double>::quiet_NaN();
  double damping = 0.0;
  double wall_friction() const { return std::isnan(friction_wall) ? friction : friction_wall; }
};

// Contact parameters (MFIX's KN/DES_EN_INPUT and KN_W/DES_EN_WALL_INPUT, per material pair).
// Resolved per pair of materials by scene/material_pairs.hpp: a particle pair of materials a
// and b takes an explicit `pairs` entry, else the mixing rule applied to each material's own
// value (or k_n / e_n here for a material without one); a particle of material a against a
// wall takes an explicit (a, wall) entry, else k_n_wall / e_n_wall when set, else a's own value.
struct ContactSpec {
  NormalLaw law = NormalLaw::LinearSpringDashpot;
  double k_n = 0.0; // N/m, particle-particle, for materials without their own
  double e_n = 1.0; // particle-particle restitution, in (0, 1]
  // Particle-wall, for every material; NaN (not set): each material's own particle value. Plain
  // doubles, not optionals, so that set-ups can write `k_n = k_n_wall = k`.
  double k_n_wall = std::numeric_limits<double>::quiet_NaN(); // N/m
  double e_n_wall = std::numeric_limits<double>::quiet_NaN();
  MixingRule k_n_mixing = MixingRule::Harmonic; // springs in series (see material_pairs.hpp)
  MixingRule e_n_mixing = MixingRule::Geometric;
  std::vector<MaterialPairSpec> pairs;
  // Hertz walls: rigid (infinite modulus) unless given.
  double wall_youngs_modulus = std::numeric_limits<double>::infinity();
  double wall_poisson_ratio = 0.0;
  EndOfContact end_of_contact = EndOfContact::Pull;
  TangentialSpec tangential;
  RollingSpec rolling;
};

struct NeighborSearchSpec {
  NeighborMethod method = NeighborMethod::VerletList; // None is forced for a single particle
  double skin = -1.0;                                 // m; < 0: 0.1 of the largest diameter
};

struct ParticleSpec {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double radius = 0.0;
  int material = 0;
  Vec3 angular_velocity = Vec3::Zero(); // rad/s; only a model with torques lets it act
  // Held where it is, at rest (a rough wall made of spheres): it takes part in contacts as a
  // body of infinite mass and never moves (Particles: inv_mass 0; Engine: no acceleration).
  bool fixed = false;
};

struct TimeStepSpec {
  enum class Kind {
    Value,                   // dt given in seconds
    FractionOfCollisionTime, // dt = value * shortest collision time of the scene's contacts
    MfixRule                 // MFIX: particle-particle collision time (m* = m/2) / 50
  };
  Kind kind = Kind::Value;
  double value = 0.0;
};

// When an output writes a frame: every N steps, or every given interval of simulated time.
// every_time writes at the first step at or past each multiple k * every_time (k = 0, 1, ...),
// never before one and at most once a step; "at" allows a rounding tolerance of 1e-9 relative
// (base/time_reached.hpp, the same rule as end_time). An interval no longer than the step
// writes every step. The initial state (step 0) is always written.
struct Cadence {
  long every_steps = 0;    // > 0: every N steps
  double every_time = 0.0; // > 0: at the first step at or past each multiple of this, s
};

enum class VtkEncoding { Binary, Ascii }; // Binary: appended raw data, zlib-compressed

struct VtkOutput {
  std::string folder; // holds particles.pvd, particles_NNNNNN.vtp, walls.vtp
  Cadence cadence;
  VtkEncoding encoding = VtkEncoding::Binary;
  bool contacts = false; // also contacts.pvd, contacts_NNNNNN.vtp: the contact network
};

struct TrajectoryCsvOutput {
  std::string file;
  Cadence cadence;
};

// checkpoint: {file, every_steps | every_time}: the whole state of the run, to resume it from
// (io/checkpoint.hpp); written at this cadence, when the run ends and when it is interrupted.
struct CheckpointOutput {
  std::string file;
  Cadence cadence;
};

// discharge_csv: {file}: a row for each particle that left through an outlet (when, which
// outlet, the particle as it left), written as they leave.
struct DischargeCsvOutput {
  std::string file;
};

// end_state: {file}: the particles as the run leaves them (its end, or the step it was
// interrupted at), as a particle file a scene reads back (`particles: {file, columns}`), every
// number written to round-trip exactly (io/end_state.hpp).
struct EndStateOutput {
  std::string file;
};

struct Outputs {
  std::optional<VtkOutput> vtk;
  std::optional<TrajectoryCsvOutput> trajectory_csv;
  std::optional<DischargeCsvOutput> discharge_csv;
  std::optional<EndStateOutput> end_state;
  bool any() const { return vtk || trajectory_csv || discharge_csv || end_state; }
};

struct Scene {
  std::string source; // file it was read from, for messages
  Vec3 gravity = Vec3::Zero();
  std::vector<Material> materials;
  ContactSpec contact;
  std::vector<PlaneWall> walls;
  std::vector<CylinderWall> cylinders; // cylinder walls; their indices follow the planes'
  // Triangle mesh walls (walls/triangle_mesh.hpp); their triangles' indices follow the cylinders'.
  std::vector<TriangleMesh> meshes;
  // Regions that take particles out of the run after each step (walls/outlet.hpp); none by
  // default.
  std::vector<Outlet> outlets;
  // Periodic boundaries along any of x, y, z (neighbor/periodic_box.hpp); none by default.
  PeriodicBox periodic;
  std::vector<ParticleSpec> particles;
  // The particle file they were read from (particles: {file}), as the reader resolved it from
  // the scene's folder; empty when they are listed, inserted or built in code.
  std::string particles_file;
  // A uniform gas acting on every particle (drag and buoyancy); none: vacuum, and nothing of
  // the gas is built (forces/uniform_gas.hpp).
  std::optional<GasSpec> gas;
  NeighborSearchSpec neighbor_search;
  int threads = 0; // threads of the particle and contact loops, at most kMaxThreads; 0:
                   // OMP_NUM_THREADS if set, else 1 (resolve_threads), read once when the
                   // scene is composed
  // Particles may start overlapping walls or each other: set-ups that start compressed (MFIX
  // DEM03). Otherwise an initial overlap is refused (scene/start_checks.hpp).
  bool allow_initial_overlap = false;
  // Keep the run's energy balance (simulation/engine.hpp, EnergyBalance; doc/physics.md section
  // 11): the contacts sum their energies at each evaluation, in loops of their own, and `vdem
  // run` reports it. Off, a run pays nothing for it.
  bool energy = false;
  // Before a run: the step against the stiffest contact's stability limit, and the distance a
  // particle can travel in a step. Refuse (an input error), warn, or skip.
  enum class StabilityPolicy { Refuse, Warn, Off } stability_check = StabilityPolicy::Refuse;
  IntegratorKind integrator = IntegratorKind::VelocityVerlet;
  TimeStepSpec time_step;
  // A run ends at the first step whose time is at or past end_time (to a relative 1e-9, see
  // base/time_reached.hpp): never short of it, past it by less than one step.
  double end_time = 0.0; // s
  Outputs outputs;
  std::optional<CheckpointOutput> checkpoint;
  // A hash of the canonical value of each top-level key that determines the numbers of a run
  // (every key but end_time, outputs, checkpoint, stability_check; the particles as loaded, so a
  // particle file's content counts), filled by the scene reader: a checkpoint records it and a
  // resume compares it key by key. Empty for a scene built in code.
  std::vector<std::pair<std::string, std::uint64_t>> fingerprint;
};

// The floor: the first wall whose inward normal points against gravity; null without gravity or
// without such a wall.
inline const PlaneWall* floor_wall(const Scene& s) {
  const double g = s.gravity.norm();
  if (!(g > 0.0))
    return nullptr;
  for (const PlaneWall& w : s.walls)
    if (w.normal.dot(s.gravity / g) < -0.999)
      return &w;
  return nullptr;
}

} // namespace vdem
