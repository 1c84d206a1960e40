#pragma once
// Particle data as a structure of arrays: each quantity is its own contiguous array, indexed by
// particle slot. Ids are stable labels carried with the particle (slots may be reordered later).
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace vdem {

using Vec3 = Eigen::Vector3d;

struct Particles {
  std::vector<Vec3> position;     // m
  std::vector<Vec3> velocity;     // m/s
  std::vector<Vec3> acceleration; // m/s^2, total (contacts + body forces), at the current state
  std::vector<Vec3> force;        // N, contact forces only
  std::vector<double> radius;     // m
  std::vector<double> mass;       // kg
  std::vector<double> inv_mass;   // 1/kg
  std::vector<int> material;      // index into Scene::materials
  std::vector<int> id;            // stable label
  std::vector<int> contacts;      // number of contacts at the last force evaluation

  std::size_t size() const { return position.size(); }

  void add(const Vec3& x, const Vec3& v, double r, double density, int material_index, int pid) {
    const double m = density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
    position.push_back(x);
    velocity.push_back(v);
    acceleration.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    material.push_back(material_index);
    id.push_back(pid);
    contacts.push_back(0);
  }
};

} // namespace vdem
