#include "io/scene_outputs.hpp"

#include "base/errors.hpp"
#include "contact/contact_forces.hpp"
#include "io/end_state.hpp"
#include "scene/properties.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vdem {

namespace {

namespace fs = std::filesystem;

// Whether `file` is one the VTK series in `folder` writes (its .pvd, a frame, the walls, or one
// of their temporaries): a trajectory written there would be overwritten, or overwrite it.
bool written_by_vtk_series(const fs::path& file, const fs::path& folder) {
  const fs::path f = fs::weakly_canonical(fs::absolute(file));
  if (f.parent_path() != fs::weakly_canonical(fs::absolute(folder)))
    return false;
  std::string name = f.filename().string();
  if (name.ends_with(".part"))
    name.resize(name.size() - 5);
  if (name == VtkSeriesWriter::kWallsFile)
    return true;
  for (const std::string base :
       {VtkSeriesWriter::kDefaultBasename, VtkSeriesWriter::kContactsBasename,
        VtkSeriesWriter::kWallsBasename})
    if (name == base + ".pvd" || (name.starts_with(base + "_") && name.ends_with(".vtp")))
      return true;
  return false;
}

// Where the scene's outputs go, output_dir replacing their folders (file names kept).
std::string vtk_folder_of(const Scene& s, const std::optional<std::string>& output_dir) {
  return s.outputs.vtk ? (output_dir ? *output_dir : s.outputs.vtk->folder) : "";
}
std::string in_output_dir(const std::string& file, const std::optional<std::string>& output_dir) {
  return output_dir ? (fs::path(*output_dir) / fs::path(file).filename()).string() : file;
}
std::string csv_path_of(const Scene& s, const std::optional<std::string>& output_dir) {
  return s.outputs.trajectory_csv ? in_output_dir(s.outputs.trajectory_csv->file, output_dir) : "";
}

std::string discharge_path_of(const Scene& s, const std::optional<std::string>& output_dir) {
  return s.outputs.discharge_csv ? in_output_dir(s.outputs.discharge_csv->file, output_dir) : "";
}
std::string end_state_path_of(const Scene& s, const std::optional<std::string>& output_dir) {
  return s.outputs.end_state ? in_output_dir(s.outputs.end_state->file, output_dir) : "";
}
bool same_file(const std::string& a, const std::string& b) {
  return !a.empty() && !b.empty() &&
         fs::weakly_canonical(fs::absolute(a)) == fs::weakly_canonical(fs::absolute(b));
}

} // namespace

SceneOutputs::SceneOutputs(const Scene& scene, double dt,
                           const std::optional<std::string>& output_dir, const OutputsState* resume)
    : walls_(scene.walls), cylinders_(scene.cylinders), meshes_(scene.meshes),
      walls_written_(resume != nullptr), walls_move_(scene_has_moving_walls(scene)) {
  const auto& v = scene.outputs.vtk;
  const auto& c = scene.outputs.trajectory_csv;
  const std::string vtk_folder = vtk_folder_of(scene, output_dir);
  if (c) {
    csv_path_ = csv_path_of(scene, output_dir);
    const fs::path f = csv_path_;
    if (v && written_by_vtk_series(f, vtk_folder))
      throw InputError(scene.source, "outputs.trajectory_csv.file",
                       fmt::format("'{}' is a file of the VTK series in '{}': give the "
                                   "trajectory another name",
                                   csv_path_, vtk_folder));
  }
  if (v) {
    vtk_ = std::make_unique<VtkSeriesWriter>(vtk_folder, v->encoding);
    if (walls_move_)
      moving_walls_ = std::make_unique<VtkSeriesWriter>(vtk_folder, v->encoding,
                                                        VtkSeriesWriter::kWallsBasename);
    if (v->contacts)
      contacts_ = std::make_unique<VtkSeriesWriter>(vtk_folder, v->encoding,
                                                    VtkSeriesWriter::kContactsBasename);
    vtk_schedule_.emplace(v->cadence, dt);
    if (resume) {
      vtk_->resume(resume->vtk_frame_times);
      if (contacts_) // the same frames (a checkpoint of a run without them lists missing files)
        contacts_->resume(resume->vtk_frame_times);
      if (moving_walls_)
        moving_walls_->resume(resume->vtk_frame_times);
      vtk_schedule_->set_next_time(resume->vtk_next_time);
    }
  }
  if (c) {
    if (resume && resume->csv_bytes < 0)
      throw InputError(scene.source, "outputs.trajectory_csv",
                       "the checkpoint was written by a run without a trajectory");
    csv_ = std::make_unique<TrajectoryCsvWriter>(
        csv_path_, resume ? std::optional<long long>(resume->csv_bytes) : std::nullopt);
    csv_schedule_.emplace(c->cadence, dt);
    if (resume)
      csv_schedule_->set_next_time(resume->csv_next_time);
  }
  if (scene.outputs.discharge_csv) {
    discharge_path_ = discharge_path_of(scene, output_dir);
    const fs::path f = fs::weakly_canonical(fs::absolute(discharge_path_));
    if ((v && written_by_vtk_series(f, vtk_folder)) ||
        (c && f == fs::weakly_canonical(fs::absolute(csv_path_))))
      throw InputError(scene.source, "outputs.discharge_csv.file",
                       fmt::format("'{}' is written by another output: give the discharge "
                                   "another name",
                                   discharge_path_));
    discharge_ = std::make_unique<AtomicFile>(discharge_path_);
    discharge_->print("time,outlet,id,radius,mass,x,y,z,vx,vy,vz\n");
  }
  if (scene.outputs.end_state) {
    end_state_path_ = end_state_path_of(scene, output_dir);
    const auto refuse = [&](const std::string& what) {
      throw InputError(
          scene.source, "outputs.end_state.file",
          fmt::format("'{}' is {}: give the end state another name", end_state_path_, what));
    };
    if (v && written_by_vtk_series(end_state_path_, vtk_folder))
      refuse(fmt::format("a file of the VTK series in '{}'", vtk_folder));
    if (same_file(end_state_path_, csv_path_))
      refuse("the trajectory CSV");
    if (same_file(end_state_path_, discharge_path_))
      refuse("the discharge CSV");
    // Written over its own input, the scene would start from its end the next time it ran.
    if (same_file(end_state_path_, scene.particles_file))
      refuse("the particle file this scene reads");
    if (fs::is_directory(end_state_path_))
      refuse("a folder");
    if (fs::is_regular_file(end_state_path_)) { // never a stale end state under its name
      // Only a file vdem wrote as an end state is removed: never a scene, a mesh or a checkpoint
      // that happens to be named so.
      std::ifstream in(end_state_path_);
      std::string first;
      std::getline(in, first);
      if (!first.starts_with(kEndStateFirstLine))
        refuse("a file that is not an end state (its first line is not '" +
               std::string(kEndStateFirstLine) + "...')");
      in.close();
      std::error_code ec;
      fs::remove(end_state_path_, ec);
      if (ec)
        throw std::runtime_error(fmt::format("{}: an end state of an earlier run cannot be "
                                             "removed: {}",
                                             end_state_path_, ec.message()));
    }
    end_state_ = std::make_unique<AtomicFile>(end_state_path_);
    source_ = scene.source;
    materials_ = scene.materials;
    periodic_ = scene.periodic;
  }
}

OutputsState SceneOutputs::state() {
  OutputsState s;
  if (vtk_) {
    s.vtk_next_time = vtk_schedule_->next_time();
    s.vtk_frame_times = vtk_->frame_times();
  }
  if (csv_) {
    s.csv_next_time = csv_schedule_->next_time();
    s.csv_bytes = csv_->flush();
  }
  return s;
}

void SceneOutputs::write_vtk(double time, const Particles& p, const ForceField* forces) {
  if (contacts_) {
    if (!forces)
      throw std::logic_error("SceneOutputs: the contact network needs the force field");
    forces->contact_network(p, network_);
  }
  vtk_->write_frame(time, p);
  if (contacts_)
    contacts_->write_contacts(time, p, network_);
  if (moving_walls_)
    write_moving_walls(time, p);
}

// Each wall where its motion has taken it at `time` (walls/motion.hpp), as the walls' frame.
void SceneOutputs::write_moving_walls(double time, const Particles& p) {
  std::vector<PlaneWall> walls = walls_;
  for (PlaneWall& w : walls)
    w.point = w.motion.apply(w.point, time);
  std::vector<CylinderWall> cylinders = cylinders_;
  for (CylinderWall& c : cylinders)
    c.point = c.motion.apply(c.point, time);
  std::vector<TriangleMesh> meshes = meshes_;
  for (TriangleMesh& m : meshes)
    if (m.motion.moves())
      for (Vec3& v : m.vertices)
        v = m.motion.apply(v, time);
  moving_walls_->write_walls(walls, p, cylinders, meshes, time);
}

void SceneOutputs::observe(long step, double time, const Particles& p, const ForceField* forces) {
  if (vtk_) {
    if (!walls_written_ && !walls_move_) {
      vtk_->write_walls(walls_, p, cylinders_, meshes_);
      walls_written_ = true;
    }
    if (vtk_schedule_->due(step, time)) {
      write_vtk(time, p, forces);
      vtk_step_ = step;
    }
  }
  if (csv_ && csv_schedule_->due(step, time)) {
    csv_->write(time, p);
    csv_step_ = step;
  }
}

void SceneOutputs::observe_outflow(const std::vector<OutflowEvent>& outflow,
                                   const std::vector<Outlet>& outlets) {
  if (!discharge_)
    return;
  for (; discharged_ < outflow.size(); ++discharged_) {
    const OutflowEvent& e = outflow[discharged_];
    discharge_->print(
        "{:.17g},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", e.time,
        outlets[static_cast<std::size_t>(e.outlet)].name, e.id, e.radius, e.mass, e.position.x(),
        e.position.y(), e.position.z(), e.velocity.x(), e.velocity.y(), e.velocity.z());
  }
}

void SceneOutputs::write_last(long step, double time, const Particles& p,
                              const ForceField* forces) {
  if (vtk_ && vtk_step_ != step) {
    write_vtk(time, p, forces);
    vtk_step_ = step;
  }
  if (csv_ && csv_step_ != step) {
    csv_->write(time, p);
    csv_step_ = step;
  }
}

void SceneOutputs::check_not_an_output(const Scene& scene,
                                       const std::optional<std::string>& output_dir,
                                       const std::string& path, const std::string& key) {
  const char* what = nullptr;
  if (same_file(path, csv_path_of(scene, output_dir)))
    what = "the trajectory CSV";
  else if (same_file(path, discharge_path_of(scene, output_dir)))
    what = "the discharge CSV";
  else if (same_file(path, end_state_path_of(scene, output_dir)))
    what = "the end state";
  else if (scene.outputs.vtk && written_by_vtk_series(path, vtk_folder_of(scene, output_dir)))
    what = "a file of the VTK series";
  if (what)
    throw InputError(scene.source, key,
                     fmt::format("'{}' is {}: give it another name", path, what));
}

SceneOutputs::~SceneOutputs() {
  if (end_state_)
    end_state_->discard();
}

void SceneOutputs::write_end_state(long step, double time, const Particles& p) {
  if (!end_state_)
    return;
  vdem::write_end_state(*end_state_, source_, materials_, periodic_, step, time, p);
  end_state_->commit();
  end_state_.reset();
}

void SceneOutputs::finish() {
  if (csv_)
    csv_->close();
  if (discharge_) {
    discharge_->commit();
    discharge_.reset();
  }
}

std::string SceneOutputs::describe() const {
  std::string s;
  if (vtk_)
    s += fmt::format("VTK series: {} (walls: {})\n", vtk_->collection_path(),
                     moving_walls_ ? moving_walls_->collection_path()
                                   : vtk_->folder() + "/" + VtkSeriesWriter::kWallsFile);
  if (contacts_)
    s += fmt::format("contact network: {}\n", contacts_->collection_path());
  if (csv_)
    s += fmt::format("trajectory: {}\n", csv_path_);
  if (discharge_)
    s += fmt::format("discharge: {}\n", discharge_path_);
  if (end_state_)
    s += fmt::format("end state: {} (when the run ends)\n", end_state_path_);
  return s;
}

} // namespace vdem
