#pragma once
// ParaView output through the VTK library: one .vtp of the particles per frame, a .pvd collection
// of the frames with their simulated times (so ParaView opens the series as one time-aware
// source), and the walls as polygons in walls.vtp. Each frame is written to a temporary name and
// renamed, and the collection is rewritten (also by rename) after every frame, so a run that
// stops early leaves a .pvd whose every listed frame exists and is whole.
#include "base/particles.hpp"
#include "contact/contact_network.hpp"
#include "scene/scene.hpp"
#include "walls/cylinder.hpp"
#include "walls/plane.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace vdem {

class VtkSeriesWriter {
public:
  // Creates the folder; throws std::runtime_error naming it if that fails.
  static constexpr const char* kDefaultBasename = "particles";
  static constexpr const char* kContactsBasename = "contacts";
  static constexpr const char* kWallsFile = "walls.vtp";
  VtkSeriesWriter(std::string folder, VtkEncoding encoding,
                  std::string basename = kDefaultBasename);

  void write_frame(double time, const Particles& p);
  // The contact network at the state p as one frame (the series' basename is then `contacts`):
  // points are the particle centres, then each wall contact's point; a line cell joins the
  // centres of each touching pair, a vertex cell marks each wall contact, with cell data in
  // VTK's cell order (vertices first, then lines): normal_force (N, signed, > 0 repulsive),
  // normal_force_vector, tangential_force, force (their sum: on i from j; j gets -force),
  // normal (from j or the wall to i), contact_point, overlap (m), sliding (0/1), id_i, id_j
  // (particle ids; -1 for a wall) and wall (its index; -1 for a pair).
  void write_contacts(double time, const Particles& p, const ContactNetwork& network);
  // The walls: each plane a polygon, clipped to the box around the walls and particles; each
  // cylinder a band of kCylinderSides quads as long as the particles reach along its axis (with a
  // margin); each mesh its triangles. Cell data: wall_index (planes, then cylinders, then each
  // mesh triangle, as in the contact network) and surface_velocity (a belt's, a turning
  // cylinder's at the quad's centre, plus a moving wall's velocity there), m/s.
  // frame_time: walls that move (walls/motion.hpp), given where they stand at that time, as the
  // series' next frame (its basename kWallsBasename: walls_000000.vtp, ..., walls.pvd); without
  // it, walls that stand still, once, in kWallsFile.
  static constexpr int kCylinderSides = 64;
  static constexpr const char* kWallsBasename = "walls";
  void write_walls(const std::vector<PlaneWall>& walls, const Particles& p,
                   const std::vector<CylinderWall>& cylinders = {},
                   const std::vector<TriangleMesh>& meshes = {},
                   std::optional<double> frame_time = std::nullopt);

  const std::string& folder() const { return folder_; }
  std::string collection_path() const;
  std::size_t frames_written() const { return frames_.size(); }
  // The times of the frames listed so far, and a series continued from them (a resumed run):
  // the collection is written at once with those frames, the next frame takes the next number.
  std::vector<double> frame_times() const {
    std::vector<double> t;
    for (const auto& f : frames_)
      t.push_back(f.first);
    return t;
  }
  void resume(const std::vector<double>& frame_times);

private:
  // The file name of frame k: basename_ and k in six digits, e.g. particles_000012.vtp.
  std::string frame_name(std::size_t k) const;
  // Adds the time to data as its field TimeValue, writes it as the series' next frame and lists
  // it in the collection.
  void write_next_frame(double time, vtkPolyData* data);
  void write_collection() const;

  std::string folder_;
  VtkEncoding encoding_;
  std::string basename_;
  std::vector<std::pair<double, std::string>> frames_; // (time, file name in folder_)
};

// The polygon where a plane cuts an axis-aligned box, in order around its centre (empty if the
// plane misses the box).
std::vector<Vec3> clip_plane_to_box(const PlaneWall& wall, const Vec3& lo, const Vec3& hi);

} // namespace vdem
