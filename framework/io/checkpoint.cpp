#include "io/checkpoint.hpp"

#include "base/errors.hpp"
#include "io/atomic_file.hpp"
#include "scene/properties.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#ifndef VDEM_VERSION
#define VDEM_VERSION "unknown"
#endif
#ifndef VDEM_COMMIT
#define VDEM_COMMIT "unknown"
#endif

namespace vdem {

namespace {

namespace fs = std::filesystem;
constexpr const char* kFormat = "vdem checkpoint";

// HDF5 prints its error stack on stderr by default; its exceptions carry what we report.
struct QuietHdf5 {
  QuietHdf5() { H5::Exception::dontPrint(); }
};

H5::StrType string_type() {
  return H5::StrType(H5::PredType::C_S1, H5T_VARIABLE);
}

template <class T> const H5::PredType& type_of();
template <> const H5::PredType& type_of<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <> const H5::PredType& type_of<long>() {
  return H5::PredType::NATIVE_LONG;
}
template <> const H5::PredType& type_of<long long>() {
  return H5::PredType::NATIVE_LLONG;
}
template <> const H5::PredType& type_of<int>() {
  return H5::PredType::NATIVE_INT;
}
template <> const H5::PredType& type_of<std::uint64_t>() {
  return H5::PredType::NATIVE_UINT64;
}
template <> const H5::PredType& type_of<std::uint8_t>() {
  return H5::PredType::NATIVE_UINT8;
}

template <class T> void put(const H5::H5Object& o, const std::string& name, const T& v) {
  o.createAttribute(name, type_of<T>(), H5::DataSpace(H5S_SCALAR)).write(type_of<T>(), &v);
}
void put(const H5::H5Object& o, const std::string& name, const std::string& v) {
  o.createAttribute(name, string_type(), H5::DataSpace(H5S_SCALAR)).write(string_type(), v);
}

// An array of rows of `width` values of T (width 1: a plain list).
template <class T>
void put_array(const H5::Group& g, const std::string& name, const T* data, std::size_t rows,
               std::size_t width) {
  const hsize_t dims[2] = {rows, width};
  const H5::DataSpace space(width == 1 ? 1 : 2, dims);
  const H5::DataSet ds = g.createDataSet(name, type_of<T>(), space);
  if (rows > 0)
    ds.write(data, type_of<T>());
}
void put_vec3(const H5::Group& g, const std::string& name, const std::vector<Vec3>& v) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three packed doubles");
  put_array(g, name, v.empty() ? nullptr : v.front().data(), v.size(), 3);
}

// Reading: every problem is an InputError naming the checkpoint and the item.
class Reader {
public:
  Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& item, const std::string& problem) const {
    throw InputError(path_, item, problem);
  }

  template <class T> T get(const H5::H5Object& o, const std::string& name) const {
    if (!o.attrExists(name))
      fail(name, "missing: not a whole vdem checkpoint");
    T v{};
    o.openAttribute(name).read(type_of<T>(), &v);
    return v;
  }
  std::string text(const H5::H5Object& o, const std::string& name) const {
    if (!o.attrExists(name))
      fail(name, "missing: not a whole vdem checkpoint");
    std::string v;
    const H5::Attribute a = o.openAttribute(name);
    a.read(a.getStrType(), v);
    return v;
  }

  // An array expected to hold `rows` rows of `width` values; its element type is converted.
  template <class T>
  void array(const H5::Group& g, const std::string& name, T* out, std::size_t rows,
             std::size_t width) const {
    if (!g.nameExists(name))
      fail(name, "missing: not a whole vdem checkpoint");
    const H5::DataSet ds = g.openDataSet(name);
    const H5::DataSpace space = ds.getSpace();
    hsize_t dims[2] = {0, 0};
    const int rank = space.getSimpleExtentNdims();
    if (rank < 1 || rank > 2)
      fail(name, fmt::format("has {} dimensions", rank));
    space.getSimpleExtentDims(dims);
    const std::size_t w = rank == 1 ? 1 : dims[1];
    if (dims[0] != rows || w != width)
      fail(name, fmt::format("holds {} x {} values, the run has {} x {}", dims[0], w, rows, width));
    if (rows > 0)
      ds.read(out, type_of<T>());
  }
  std::size_t rows(const H5::Group& g, const std::string& name) const {
    if (!g.nameExists(name))
      fail(name, "missing: not a whole vdem checkpoint");
    const H5::DataSpace space = g.openDataSet(name).getSpace();
    hsize_t dims[2] = {0, 0};
    space.getSimpleExtentDims(dims);
    return dims[0];
  }
  void vec3(const H5::Group& g, const std::string& name, std::vector<Vec3>& v) const {
    array(g, name, v.empty() ? nullptr : v.front().data(), v.size(), 3);
  }

private:
  std::string path_;
};

} // namespace

std::vector<std::pair<std::string, std::uint64_t>> run_fingerprint(const Scene& scene) {
  auto f = scene.fingerprint;
  f.emplace_back("time step (resolved)", std::bit_cast<std::uint64_t>(resolve_time_step(scene)));
  f.emplace_back("threads (resolved)", static_cast<std::uint64_t>(resolve_threads(scene)));
  return f;
}

namespace {

void write_contents(const H5::H5File& file, const Scene& scene, const std::string& integrator,
                    double time, double dt, const CheckpointData& data) {
  {
    const H5::Group root = file.openGroup("/");
    put(root, "format", std::string(kFormat));
    put(root, "format_version", kCheckpointFormatVersion);
    put(root, "vdem_version", std::string(VDEM_VERSION));
    put(root, "vdem_commit", std::string(VDEM_COMMIT));
    put(root, "scene_file", scene.source);
    put(root, "integrator", integrator);
    put(root, "step", data.engine.steps);
    put(root, "evaluations", data.engine.evaluations);
    put(root, "time", time);
    put(root, "dt", dt);
    put(root, "checkpoint_next_time", data.checkpoint_next_time);

    const H5::Group fp = file.createGroup("scene_fingerprint");
    for (const auto& [key, hash] : run_fingerprint(scene))
      put(fp, key, hash);

    const Particles& p = data.engine.particles;
    const H5::Group g = file.createGroup("particles");
    put(g, "rotates", static_cast<int>(p.rotates()));
    put_array(g, "id", p.id.data(), p.size(), 1);
    put_vec3(g, "position", p.position);
    put_vec3(g, "velocity", p.velocity);
    put_vec3(g, "acceleration", p.acceleration);
    put_vec3(g, "force", p.force);
    put_array(g, "contacts", p.contacts.data(), p.size(), 1);
    if (p.rotates()) {
      put_vec3(g, "angular_velocity", p.angular_velocity);
      put_vec3(g, "angular_acceleration", p.angular_acceleration);
      put_vec3(g, "torque", p.torque);
    }
    if (!data.engine.list_built_at.empty())
      put_vec3(g, "list_built_at", data.engine.list_built_at);

    const H5::Group ig = file.createGroup("integrator");
    for (const NamedArray& a : data.engine.integrator)
      put_vec3(ig, a.name, a.values);

    const H5::Group hg = file.createGroup("contact_history");
    for (const HistoryTable& t : data.engine.contact_history) {
      const H5::Group tg = hg.createGroup(t.name);
      put(tg, "state_type", t.state_type);
      put(tg, "doubles_per_state", static_cast<long long>(t.doubles_per_state));
      put_array(tg, "keys", t.keys.data(), t.keys.size(), 1);
      put_array(tg, "touching", t.touching.data(), t.touching.size(), 1);
      put_array(tg, "states", t.states.data(), t.keys.size(), t.doubles_per_state);
    }

    const OutputsState& o = data.outputs;
    const H5::Group og = file.createGroup("outputs");
    put(og, "vtk_next_time", o.vtk_next_time);
    put(og, "csv_next_time", o.csv_next_time);
    put(og, "csv_bytes", o.csv_bytes);
    put_array(og, "vtk_frame_times", o.vtk_frame_times.data(), o.vtk_frame_times.size(), 1);
  }
}

} // namespace

void write_checkpoint(const std::string& path, const Scene& scene, const std::string& integrator,
                      double time, double dt, const CheckpointData& data) {
  static const QuietHdf5 quiet;
  // HDF5 builds the file in memory (its core driver, no backing store) and we write the image:
  // HDF5's C++ destructors swallow a failed close, so on a full disk it could leave a short file
  // that looks whole; our own writes check every status (AtomicFile).
  std::string image;
  try {
    H5::FileAccPropList in_memory;
    in_memory.setCore(1 << 20, false);
    H5::H5File file("checkpoint", H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, in_memory);
    write_contents(file, scene, integrator, time, dt, data);
    file.flush(H5F_SCOPE_GLOBAL);
    const ssize_t size = H5Fget_file_image(file.getId(), nullptr, 0);
    if (size <= 0)
      throw H5::FileIException("H5Fget_file_image", "no file image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file.getId(), image.data(), image.size()) != size)
      throw H5::FileIException("H5Fget_file_image", "the file image changed size");
    file.close();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot be written: HDF5: {} ({})", path,
                                         e.getDetailMsg(), e.getFuncName()));
  }
  write_file_atomically(path, image, true);
}

void read_checkpoint(const std::string& path, const Scene& scene, const std::string& integrator,
                     CheckpointData& data) {
  static const QuietHdf5 quiet;
  const Reader r(path);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    r.fail("(file)", fs::exists(path, ec) ? "is not a regular file" : "does not exist");
  if (H5::H5File::isHdf5(path) <= 0)
    r.fail("(file)", "is not an HDF5 file, so not a vdem checkpoint");
  try {
    const H5::H5File file(path, H5F_ACC_RDONLY);
    const H5::Group root = file.openGroup("/");
    if (!root.attrExists("format") || r.text(root, "format") != kFormat)
      r.fail("format", "not a vdem checkpoint (an HDF5 file without format = 'vdem checkpoint')");
    if (const int v = r.get<int>(root, "format_version"); v != kCheckpointFormatVersion)
      r.fail("format_version", fmt::format("checkpoint format {}, this vdem reads format {}", v,
                                           kCheckpointFormatVersion));
    if (const std::string v = r.text(root, "vdem_version"); v != VDEM_VERSION)
      r.fail("vdem_version",
             fmt::format("written by vdem {}, this is vdem {}", shown(v), VDEM_VERSION));
    if (const std::string v = r.text(root, "integrator"); v != integrator)
      r.fail("integrator", fmt::format("written by a run with integrator {}, the scene has {}",
                                       shown(v), integrator));

    // The scene, key by key: the first that differs is named.
    if (!file.nameExists("scene_fingerprint"))
      r.fail("scene_fingerprint", "missing: not a whole vdem checkpoint");
    const H5::Group fp = file.openGroup("scene_fingerprint");
    const auto expected = run_fingerprint(scene);
    std::map<std::string, std::uint64_t> saved;
    for (int i = 0; i < fp.getNumAttrs(); ++i) {
      const H5::Attribute a = fp.openAttribute(static_cast<unsigned>(i));
      std::uint64_t h = 0;
      a.read(H5::PredType::NATIVE_UINT64, &h);
      saved[a.getName()] = h;
    }
    const std::string written_for = r.text(root, "scene_file");
    for (const auto& [key, hash] : expected) {
      const auto it = saved.find(key);
      if (it == saved.end() || it->second != hash)
        r.fail("scene_fingerprint",
               fmt::format("written for another scene ({}): its '{}' {} in {}", shown(written_for),
                           key, it == saved.end() ? "is not given" : "differs", scene.source));
      saved.erase(it);
    }
    if (!saved.empty())
      r.fail("scene_fingerprint",
             fmt::format("written for another scene ({}): it gives '{}', which {} does not",
                         shown(written_for), saved.begin()->first, scene.source));

    EngineState& e = data.engine;
    e.steps = r.get<long>(root, "step");
    e.evaluations = r.get<long>(root, "evaluations");
    if (e.steps < 0 || e.evaluations < 0)
      r.fail("step", fmt::format("{} is negative", e.steps));
    data.checkpoint_next_time = r.get<double>(root, "checkpoint_next_time");

    Particles& p = e.particles;
    const H5::Group g = file.openGroup("particles");
    if (r.get<int>(g, "rotates") != static_cast<int>(p.rotates()))
      r.fail("particles.rotates", "the checkpoint's particles rotate and the run's do not, or "
                                  "the other way round");
    std::vector<int> ids(p.size());
    r.array(g, "id", ids.data(), p.size(), 1);
    if (ids != p.id)
      r.fail("particles.id", "the particles' ids are not the scene's");
    r.vec3(g, "position", p.position);
    r.vec3(g, "velocity", p.velocity);
    r.vec3(g, "acceleration", p.acceleration);
    r.vec3(g, "force", p.force);
    r.array(g, "contacts", p.contacts.data(), p.size(), 1);
    if (p.rotates()) {
      r.vec3(g, "angular_velocity", p.angular_velocity);
      r.vec3(g, "angular_acceleration", p.angular_acceleration);
      r.vec3(g, "torque", p.torque);
    }
    if (!e.list_built_at.empty()) // periodic boundaries with a Verlet list: sized by the run
      r.vec3(g, "list_built_at", e.list_built_at);

    // The integrator's history: each array the run's scheme keeps, of the size it was saved at
    // (empty before a multistep scheme's first step).
    const H5::Group ig = file.openGroup("integrator");
    if (ig.getNumObjs() != e.integrator.size())
      r.fail("integrator", fmt::format("holds {} history arrays, {} keeps {}", ig.getNumObjs(),
                                       integrator, e.integrator.size()));
    for (NamedArray& a : e.integrator) {
      a.values.assign(r.rows(ig, a.name), Vec3::Zero());
      r.vec3(ig, a.name, a.values);
    }

    const H5::Group hg = file.openGroup("contact_history");
    if (hg.getNumObjs() != e.contact_history.size())
      r.fail("contact_history", fmt::format("holds {} tables, the run's contact model keeps {}",
                                            hg.getNumObjs(), e.contact_history.size()));
    for (HistoryTable& t : e.contact_history) {
      if (!hg.nameExists(t.name))
        r.fail("contact_history." + t.name, "missing");
      const H5::Group tg = hg.openGroup(t.name);
      const std::string type = r.text(tg, "state_type");
      const auto width = r.get<long long>(tg, "doubles_per_state");
      if (type != t.state_type || width != static_cast<long long>(t.doubles_per_state))
        r.fail("contact_history." + t.name,
               fmt::format("holds states of type {} ({} doubles), the run's are {} ({})",
                           shown(type), width, t.state_type, t.doubles_per_state));
      const std::size_t n = r.rows(tg, "keys");
      t.keys.resize(n);
      t.touching.resize(n);
      t.states.resize(n * t.doubles_per_state);
      r.array(tg, "keys", t.keys.data(), n, 1);
      r.array(tg, "touching", t.touching.data(), n, 1);
      r.array(tg, "states", t.states.data(), n, t.doubles_per_state);
    }

    OutputsState& o = data.outputs;
    const H5::Group og = file.openGroup("outputs");
    o.vtk_next_time = r.get<double>(og, "vtk_next_time");
    o.csv_next_time = r.get<double>(og, "csv_next_time");
    o.csv_bytes = r.get<long long>(og, "csv_bytes");
    o.vtk_frame_times.assign(r.rows(og, "vtk_frame_times"), 0.0);
    r.array(og, "vtk_frame_times", o.vtk_frame_times.data(), o.vtk_frame_times.size(), 1);
  } catch (const H5::Exception& e) {
    r.fail("(file)",
           fmt::format("cannot be read: HDF5: {} ({})", e.getDetailMsg(), e.getFuncName()));
  }
}

} // namespace vdem
