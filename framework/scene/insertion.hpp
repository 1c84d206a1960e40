#pragma once
// Filling a region with particles at the start of a run (a scene's `insert:` blocks): a count or
// a solid fraction of spheres whose radii follow a size distribution, placed at random where
// they overlap nothing (random sequential addition), reproducibly from a seed. The scene reader
// (io/scene_yaml.cpp) turns each block into an InsertSpec and appends what insert_particles
// returns to the scene's particles. doc/physics.md section 17 explains the choices.
#include "neighbor/periodic_box.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdem {

// Radii by number: every particle's radius is an independent draw.
struct SizeDistribution {
  enum class Kind {
    Constant,  // radius
    Uniform,   // uniform in [min, max]
    Normal,    // normal (mean, std), truncated to [min, max]
    LogNormal, // ln r normal (ln median, sigma), truncated to [min, max]
    List       // radii[k] with fractions[k], by number or by volume
  };
  Kind kind = Kind::Constant;
  double radius = 0.0;                  // Constant
  double min = 0.0, max = 0.0;          // Uniform; the truncation of Normal and LogNormal
  double mean = 0.0, std = 0.0;         // Normal
  double median = 0.0, sigma = 0.0;     // LogNormal
  std::vector<double> radii, fractions; // List: fractions sum to 1
  bool by_volume = false;               // List: fractions of the volume (mass), not the count
  // The probability of each of `radii` by number (List).
  std::vector<double> number_fractions() const;
};

// The region to fill: an axis-aligned box, or a cylinder from `base` along `axis` (unit) for
// `length`, of `radius`. A particle is placed whole inside it.
struct InsertRegion {
  enum class Kind { Box, Cylinder };
  Kind kind = Kind::Box;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero(); // Box
  Vec3 base = Vec3::Zero(), axis = Vec3::UnitZ();
  double radius = 0.0, length = 0.0; // Cylinder
  double volume() const;
};

// The most particles a scene's blocks may insert in all (some 10 GB of particle state; the
// reader's SceneLimits may lower it).
inline constexpr long kMaxInserted = 100000000;

struct InsertSpec {
  InsertRegion region;
  std::optional<long> count;            // this many particles; or
  std::optional<double> solid_fraction; // particles until their volume reaches this of the region's
  SizeDistribution size;
  int material = 0;
  Vec3 velocity = Vec3::Zero();
  bool fixed = false; // the particles held at rest (ParticleSpec::fixed)
  std::uint64_t seed = 0;
  long attempts = 1000;          // tries to place one particle before giving up
  long max_count = kMaxInserted; // the most particles a solid fraction may take
};

// Why a block could not be filled (the scene reader adds the file, key and line).
class InsertionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The random stream of a block: std::mt19937_64, whose sequence the C++ standard fixes, turned
// into numbers by this code (not by std::*_distribution, whose algorithms differ between
// standard libraries), so a seed gives the same particles with any compiler.
class InsertionRandom {
public:
  explicit InsertionRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform(); // in [0, 1), 53 random bits
  double normal();  // standard normal, Box-Muller
private:
  std::mt19937_64 engine_;
  std::optional<double> spare_;
};

// One radius from the distribution.
double draw_radius(const SizeDistribution& d, InsertionRandom& random);

// The particles of one block: the radii drawn first (a count, or until their volume reaches
// solid_fraction x the region's volume), then placed largest first, each at the first of up to
// `attempts` uniform positions in the region where it overlaps none of `existing`, of the
// particles placed before it, or of `walls`, `cylinders` and `meshes` (and lies on the inner side
// of every wall). Throws
// InsertionError when a particle finds no place. With periodic axes in `box`, a position is
// also tested at its images across the faces it is near, so no two particles overlap through a
// face.
std::vector<ParticleSpec> insert_particles(const InsertSpec& spec,
                                           const std::vector<ParticleSpec>& existing,
                                           const std::vector<PlaneWall>& walls,
                                           const PeriodicBox& box = {},
                                           const std::vector<CylinderWall>& cylinders = {},
                                           const std::vector<TriangleMesh>& meshes = {});

} // namespace vdem
