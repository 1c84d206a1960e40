#include "io/vtk_output.hpp"

#include "io/atomic_file.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIndent.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace vdem {

namespace {

vtkNew<vtkDoubleArray> vector_array(const char* name, const std::vector<Vec3>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    a->SetTuple3(static_cast<vtkIdType>(i), v[i].x(), v[i].y(), v[i].z());
  return a;
}

// Writes to path via a temporary file and a rename, so a reader never sees half a file.
void write_polydata(vtkPolyData* data, const fs::path& path, VtkEncoding encoding) {
  const fs::path tmp = path.string() + ".part";
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(data);
  if (encoding == VtkEncoding::Ascii) {
    w->SetDataModeToAscii();
  } else {
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToZLib();
  }
  // VTK reports a failed write (a full disk) by Write's result and its error code; its own
  // messages (several lines from its pipeline) are silenced, the error below names the file.
  const bool display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  const bool written = w->Write() == 1 && w->GetErrorCode() == 0;
  vtkObject::SetGlobalWarningDisplay(display);
  if (!written) {
    std::error_code ec;
    fs::remove(tmp, ec);
    const fs::space_info space =
        fs::space(path.parent_path().empty() ? "." : path.parent_path(), ec);
    const bool full =
        w->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError || (!ec && space.available == 0);
    throw std::runtime_error(
        fmt::format("{}: cannot be written: {}", path.string(),
                    full ? "No space left on device" : "VTK could not write the file"));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}: cannot be renamed to {}: {}", tmp.string(), path.string(), ec.message()));
}

} // namespace

VtkSeriesWriter::VtkSeriesWriter(std::string folder, VtkEncoding encoding, std::string basename)
    : folder_(std::move(folder)), encoding_(encoding), basename_(std::move(basename)) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_))
    throw std::runtime_error(
        fmt::format("{}: cannot create the output folder: {}", folder_, ec.message()));
}

std::string VtkSeriesWriter::collection_path() const {
  return (fs::path(folder_) / (basename_ + ".pvd")).string();
}

void VtkSeriesWriter::write_frame(double time, const Particles& p) {
  const auto n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts; // one vertex cell per particle, so the points render as is
  for (vtkIdType i = 0; i < n; ++i) {
    const Vec3& x = p.position[static_cast<std::size_t>(i)];
    points->SetPoint(i, x.x(), x.y(), x.z());
    verts->InsertNextCell(1, &i);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);

  vtkNew<vtkDoubleArray> radius, speed;
  radius->SetName("radius");
  speed->SetName("speed");
  vtkNew<vtkIntArray> id, contacts;
  id->SetName("id");
  contacts->SetName("contact_count");
  for (std::size_t i = 0; i < p.size(); ++i) {
    radius->InsertNextValue(p.radius[i]);
    speed->InsertNextValue(p.velocity[i].norm());
    id->InsertNextValue(p.id[i]);
    contacts->InsertNextValue(p.contacts[i]);
  }
  vtkPointData* pd = data->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(vector_array("velocity", p.velocity));
  pd->AddArray(speed);
  pd->AddArray(vector_array("force", p.force));
  pd->AddArray(id);
  pd->AddArray(contacts);
  if (p.rotates()) { // only scenes whose contacts exert torques carry a rotation
    pd->AddArray(vector_array("angular_velocity", p.angular_velocity));
    pd->AddArray(vector_array("torque", p.torque));
  }
  // Periodic boundaries: the box lengths each particle was wrapped by along x, y, z, so that
  // unwrapped paths can be rebuilt (x + image L); positions are written wrapped.
  if (!p.image.empty()) {
    vtkNew<vtkIntArray> image;
    image->SetName("image");
    image->SetNumberOfComponents(3);
    for (const std::array<int, 3>& k : p.image)
      image->InsertNextTuple3(k[0], k[1], k[2]);
    pd->AddArray(image);
  }
  pd->SetActiveScalars("speed");
  write_next_frame(time, data);
}

void VtkSeriesWriter::write_contacts(double time, const Particles& p,
                                     const ContactNetwork& network) {
  const std::size_t n = p.size(), nw = network.walls.size(), np = network.pairs.size();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n + nw));
  for (std::size_t i = 0; i < n; ++i)
    points->SetPoint(static_cast<vtkIdType>(i), p.position[i].x(), p.position[i].y(),
                     p.position[i].z());
  vtkNew<vtkCellArray> verts, lines;
  for (std::size_t k = 0; k < nw; ++k) {
    const Vec3& x = network.walls[k].point;
    const auto id = static_cast<vtkIdType>(n + k);
    points->SetPoint(id, x.x(), x.y(), x.z());
    verts->InsertNextCell(1, &id);
  }
  for (const ContactRecord& c : network.pairs) {
    const std::array<vtkIdType, 2> ends{static_cast<vtkIdType>(c.i), static_cast<vtkIdType>(c.j)};
    lines->InsertNextCell(2, ends.data());
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  data->SetLines(lines);

  // Cell data follow VTK's cell order in a polydata: the vertices (walls), then the lines.
  std::vector<const ContactRecord*> cells;
  cells.reserve(nw + np);
  for (const ContactRecord& c : network.walls)
    cells.push_back(&c);
  for (const ContactRecord& c : network.pairs)
    cells.push_back(&c);
  const auto vectors = [&](const char* name, auto of) {
    std::vector<Vec3> v;
    v.reserve(cells.size());
    for (const ContactRecord* c : cells)
      v.push_back(of(*c));
    return vector_array(name, v);
  };
  vtkNew<vtkDoubleArray> fn, overlap;
  fn->SetName("normal_force");
  overlap->SetName("overlap");
  vtkNew<vtkIntArray> sliding, id_i, id_j, wall;
  sliding->SetName("sliding");
  id_i->SetName("id_i");
  id_j->SetName("id_j");
  wall->SetName("wall");
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const ContactRecord& c = *cells[k];
    const bool is_wall = k < nw;
    fn->InsertNextValue(c.normal_force);
    overlap->InsertNextValue(c.overlap);
    sliding->InsertNextValue(c.sliding ? 1 : 0);
    id_i->InsertNextValue(p.id[c.i]);
    id_j->InsertNextValue(is_wall ? -1 : p.id[c.j]);
    wall->InsertNextValue(is_wall ? static_cast<int>(c.j) : -1);
  }
  vtkCellData* cd = data->GetCellData();
  cd->AddArray(fn);
  cd->AddArray(vectors("normal_force_vector",
                       [](const ContactRecord& c) { return Vec3(c.normal_force * c.normal); }));
  cd->AddArray(
      vectors("tangential_force", [](const ContactRecord& c) { return c.tangential_force; }));
  cd->AddArray(vectors("force", [](const ContactRecord& c) { return c.force(); }));
  cd->AddArray(vectors("normal", [](const ContactRecord& c) { return c.normal; }));
  cd->AddArray(vectors("contact_point", [](const ContactRecord& c) { return c.point; }));
  cd->AddArray(overlap);
  cd->AddArray(sliding);
  cd->AddArray(id_i);
  cd->AddArray(id_j);
  cd->AddArray(wall);
  cd->SetActiveScalars("normal_force");
  write_next_frame(time, data);
}

std::string VtkSeriesWriter::frame_name(std::size_t k) const {
  return fmt::format("{}_{:06d}.vtp", basename_, k);
}

void VtkSeriesWriter::write_next_frame(double time, vtkPolyData* data) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue"); // the frame's time, also inside the file itself
  t->InsertNextValue(time);
  data->GetFieldData()->AddArray(t);
  const std::string name = frame_name(frames_.size());
  write_polydata(data, fs::path(folder_) / name, encoding_);
  frames_.emplace_back(time, name);
  write_collection();
}

void VtkSeriesWriter::write_collection() const {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  root->SetAttribute("byte_order", "LittleEndian");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const auto& [time, file] : frames_) {
    vtkNew<vtkXMLDataElement> ds;
    ds->SetName("DataSet");
    ds->SetAttribute("timestep", fmt::format("{:.17g}", time).c_str());
    ds->SetAttribute("group", "");
    ds->SetAttribute("part", "0");
    ds->SetAttribute("file", file.c_str());
    collection->AddNestedElement(ds);
  }
  root->AddNestedElement(collection);
  std::ostringstream out;
  vtkIndent indent; // one element a line, so people can read it
  vtkXMLUtilities::FlattenElement(root, out, &indent, 0);
  out << "\n";
  write_file_atomically(collection_path(), out.str());
}

void VtkSeriesWriter::resume(const std::vector<double>& frame_times) {
  frames_.clear();
  for (const double t : frame_times)
    frames_.emplace_back(t, frame_name(frames_.size()));
  write_collection(); // drops any frame a crashed run wrote after the checkpoint
}

std::vector<Vec3> clip_plane_to_box(const PlaneWall& wall, const Vec3& lo, const Vec3& hi) {
  // Corners of the box, and the signed distance of each from the plane.
  std::array<Vec3, 8> c;
  std::array<double, 8> d;
  for (int i = 0; i < 8; ++i) {
    c[i] = Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    d[i] = wall.signed_distance(c[i]);
  }
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      const int j = i | bit;
      if (j == i)
        continue;
      if ((d[i] <= 0.0) != (d[j] <= 0.0)) { // the edge crosses the plane
        const double s = d[i] / (d[i] - d[j]);
        pts.push_back(c[i] + s * (c[j] - c[i]));
      }
    }
  }
  if (pts.size() < 3)
    return {};
  Vec3 centre = Vec3::Zero();
  for (const Vec3& q : pts)
    centre += q;
  centre /= static_cast<double>(pts.size());
  // Order by angle around the centre, in a basis of the plane.
  const Vec3 u = wall.normal.unitOrthogonal(), v = wall.normal.cross(u);
  std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2((a - centre).dot(v), (a - centre).dot(u)) <
           std::atan2((b - centre).dot(v), (b - centre).dot(u));
  });
  return pts;
}

void VtkSeriesWriter::write_walls(const std::vector<PlaneWall>& walls, const Particles& p,
                                  const std::vector<CylinderWall>& cylinders,
                                  const std::vector<TriangleMesh>& meshes,
                                  std::optional<double> frame_time) {
  const double t = frame_time.value_or(0.0); // the walls' velocities at it
  // The box to draw in: the particles with a margin of a few radii, reaching every wall; along
  // an axis-aligned wall's normal it stops at that wall, so the faces of a box are drawn exactly.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  double r_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
    r_max = std::max(r_max, p.radius[i]);
  }
  for (const PlaneWall& w : walls) {
    lo = lo.cwiseMin(w.point);
    hi = hi.cwiseMax(w.point);
  }
  for (const CylinderWall& c : cylinders) {
    lo = lo.cwiseMin(c.point);
    hi = hi.cwiseMax(c.point);
  }
  for (const TriangleMesh& m : meshes)
    for (const Vec3& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  if (p.size() == 0 && walls.empty() && cylinders.empty() && meshes.empty())
    return;
  const double margin = r_max > 0.0 ? 3.0 * r_max : 1.0;
  lo.array() -= margin;
  hi.array() += margin;
  for (const PlaneWall& w : walls) {
    for (int axis = 0; axis < 3; ++axis) {
      if (w.normal[axis] > 1.0 - 1e-12)
        lo[axis] = w.point[axis];
      else if (w.normal[axis] < -1.0 + 1e-12)
        hi[axis] = w.point[axis];
    }
  }
  // A tiny pad keeps a box face from lying exactly on the clipping box's edges.
  const double pad = 1e-9 * (hi - lo).norm();
  lo.array() -= pad;
  hi.array() += pad;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> index;
  index->SetName("wall_index");
  // Each wall's surface velocity (a belt's direction and speed, for a glyph), m/s.
  vtkNew<vtkDoubleArray> surface;
  surface->SetName("surface_velocity");
  surface->SetNumberOfComponents(3);
  const auto add_cell = [&](const std::vector<Vec3>& poly, int wall, const Vec3& u) {
    polys->InsertNextCell(static_cast<vtkIdType>(poly.size()));
    for (const Vec3& q : poly)
      polys->InsertCellPoint(points->InsertNextPoint(q.x(), q.y(), q.z()));
    index->InsertNextValue(wall);
    surface->InsertNextTuple3(u.x(), u.y(), u.z());
  };
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::vector<Vec3> poly = clip_plane_to_box(walls[k], lo, hi);
    if (poly.empty())
      continue;
    const Vec3 u = walls[k].surface_velocity + walls[k].motion.translational_velocity(t);
    if (!(walls[k].opening > 0.0)) {
      add_cell(poly, static_cast<int>(k), u);
      continue;
    }
    // A plate: kCylinderSides quads from the opening's rim out along rays to the clipped polygon
    // (convex, and holding the opening's centre: else the plate is drawn whole).
    const Vec3 c = walls[k].point, n = walls[k].normal;
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    const auto reach = [&](const Vec3& dir) { // distance from c along dir to the polygon's edge
      double t = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < poly.size(); ++j) {
        const Vec3 a = poly[j], b = poly[(j + 1) % poly.size()];
        const Vec3 m = n.cross(b - a); // in the plane, across the edge
        const double den = m.dot(dir);
        if (den != 0.0) {
          const double s = m.dot(a - c) / den;
          if (s > 0.0)
            t = std::min(t, s);
        }
      }
      return t;
    };
    std::vector<Vec3> rim, edge;
    bool inside = true;
    for (int s = 0; s <= kCylinderSides; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / kCylinderSides;
      const Vec3 dir = std::cos(phi) * e1 + std::sin(phi) * e2;
      const double t = reach(dir);
      inside = inside && std::isfinite(t) && t > walls[k].opening;
      rim.push_back(c + walls[k].opening * dir);
      edge.push_back(c + (std::isfinite(t) ? t : walls[k].opening) * dir);
    }
    if (!inside) {
      add_cell(poly, static_cast<int>(k), u);
      continue;
    }
    for (int s = 0; s < kCylinderSides; ++s)
      add_cell({rim[s], rim[s + 1], edge[s + 1], edge[s]}, static_cast<int>(k), u);
  }
  // A cylinder along the particles' reach on its axis, from its point if none.
  for (std::size_t k = 0; k < cylinders.size(); ++k) {
    const CylinderWall& c = cylinders[k];
    double a0 = 0.0, a1 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double a = (p.position[i] - c.point).dot(c.axis);
      a0 = std::min(a0, a);
      a1 = std::max(a1, a);
    }
    a0 -= margin;
    a1 += margin;
    const Vec3 u = c.axis.unitOrthogonal(), v = c.axis.cross(u);
    const auto rim = [&](int s, double a) {
      const double phi = 2.0 * std::numbers::pi * s / kCylinderSides;
      return Vec3(c.point + a * c.axis + c.radius * (std::cos(phi) * u + std::sin(phi) * v));
    };
    for (int s = 0; s < kCylinderSides; ++s) {
      const Vec3 q[4] = {rim(s, a0), rim(s + 1, a0), rim(s + 1, a1), rim(s, a1)};
      polys->InsertNextCell(4);
      for (const Vec3& x : q)
        polys->InsertCellPoint(points->InsertNextPoint(x.x(), x.y(), x.z()));
      index->InsertNextValue(static_cast<int>(walls.size() + k));
      const Vec3 w = c.surface_velocity(0.25 * (q[0] + q[1] + q[2] + q[3])) +
                     c.motion.translational_velocity(t);
      surface->InsertNextTuple3(w.x(), w.y(), w.z());
    }
  }
  // The meshes as they are, their triangles numbered on from the cylinders.
  int next = static_cast<int>(walls.size() + cylinders.size());
  for (const TriangleMesh& m : meshes) {
    const vtkIdType first = points->GetNumberOfPoints();
    for (const Vec3& v : m.vertices)
      points->InsertNextPoint(v.x(), v.y(), v.z());
    for (const auto& f : m.faces) {
      const vtkIdType ids[3] = {first + f[0], first + f[1], first + f[2]};
      polys->InsertNextCell(3, ids);
      index->InsertNextValue(next++);
      const Vec3 u = m.motion.moves()
                         ? m.motion.velocity_at(
                               (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0, t)
                         : Vec3::Zero();
      surface->InsertNextTuple3(u.x(), u.y(), u.z());
    }
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(index);
  data->GetCellData()->AddArray(surface);
  if (frame_time)
    write_next_frame(*frame_time, data);
  else
    write_polydata(data, fs::path(folder_) / kWallsFile, encoding_);
}

} // namespace vdem
