#include "io/scene_outputs.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace vdem {

SceneOutputs::SceneOutputs(const Scene& scene, double dt,
                           const std::optional<std::string>& output_dir)
    : walls_(scene.walls) {
  if (const auto& v = scene.outputs.vtk) {
    vtk_ = std::make_unique<VtkSeriesWriter>(output_dir ? *output_dir : v->folder, v->encoding);
    vtk_schedule_.emplace(v->cadence, dt);
  }
  if (const auto& c = scene.outputs.trajectory_csv) {
    std::filesystem::path f = c->file;
    if (output_dir)
      f = std::filesystem::path(*output_dir) / f.filename();
    csv_path_ = f.string();
    csv_ = std::make_unique<TrajectoryCsvWriter>(csv_path_);
    csv_schedule_.emplace(c->cadence, dt);
  }
}

void SceneOutputs::observe(long step, double time, const Particles& p) {
  if (vtk_) {
    if (!walls_written_) {
      vtk_->write_walls(walls_, p);
      walls_written_ = true;
    }
    if (vtk_schedule_->due(step, time))
      vtk_->write_frame(time, p);
  }
  if (csv_ && csv_schedule_->due(step, time))
    csv_->write(time, p);
}

std::string SceneOutputs::describe() const {
  std::string s;
  if (vtk_)
    s += fmt::format("VTK series: {} (walls: {}/walls.vtp)\n", vtk_->collection_path(),
                     vtk_->folder());
  if (csv_)
    s += fmt::format("trajectory: {}\n", csv_path_);
  return s;
}

} // namespace vdem
