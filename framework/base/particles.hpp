#pragma once
// Particle data as a structure of arrays: each quantity is its own contiguous array, indexed by
// particle slot. Ids are stable labels carried with the particle: slots may be reordered, and
// whatever must follow a particle (contact history, output rows) is keyed by its id.
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products, for rotation
#include <array>

#include <cstddef>
#include <numbers>
#include <vector>

namespace vdem {

using Vec3 = Eigen::Vector3d;

// v = 0 in the loops that run per particle or per contact. Eigen 3.4.0 assigns a constant
// (setZero, = Vec3::Zero()) through std::fill_n, which GCC 12 left out of line once the contact
// loops' translation unit grew: a call per particle, 11 % of a settling bed's instructions.
[[gnu::always_inline]] inline void set_zero(Vec3& v) {
  v = Vec3(0.0, 0.0, 0.0);
}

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
  // With periodic boundaries, the box lengths each particle has been wrapped by along x, y, z
  // (neighbor/periodic_box.hpp): its unwrapped position is x + image L. Empty otherwise.
  std::vector<std::array<int, 3>> image;

  // Rotation, carried only by scenes whose contact model exerts torques (empty otherwise). A
  // sphere's orientation never enters its contacts, so only the angular velocity is integrated.
  std::vector<Vec3> angular_velocity;     // rad/s
  std::vector<Vec3> angular_acceleration; // rad/s^2, torque / I, at the current state
  std::vector<Vec3> torque;               // N m, contact torques only
  std::vector<double> inv_inertia;        // 1/(kg m^2), solid sphere: I = 2/5 m r^2

  std::size_t size() const { return position.size(); }
  bool rotates() const { return rotating_; }
  // A fixed particle (held at rest) has inv_mass 0; its mass stays its own, for outputs.
  bool fixed(std::size_t i) const { return inv_mass[i] == 0.0; }
  void fix(std::size_t i) {
    inv_mass[i] = 0.0;
    any_fixed_ = true;
  }
  bool any_fixed() const { return any_fixed_; }
  // The effective mass of a contact of i and j, 1 / (1/m_i + 1/m_j): m_i m_j / (m_i + m_j), or
  // the free one's mass against a fixed particle, with no test. Two fixed particles never form
  // a contact (the neighbour lists leave such pairs out), so the sum is never zero.
  double reduced_mass(std::size_t i, std::size_t j) const {
    return 1.0 / (inv_mass[i] + inv_mass[j]);
  }
  // Whether pair (i, j) can form a contact: not if both are fixed (neither can move).
  bool may_touch(std::size_t i, std::size_t j) const {
    return !any_fixed_ || !(fixed(i) && fixed(j));
  }

  void add(const Vec3& x, const Vec3& v, double r, double density, int material_index, int pid) {
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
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
    if (rotating_)
      add_rotation_of(size() - 1);
  }

  // Room for n particles in every array add() fills, so that n adds allocate each array once, at
  // its size (push_back's growth alone leaves up to half of it unused: 1e6 spheres, ~100 MB).
  void reserve(std::size_t n) {
    position.reserve(n);
    velocity.reserve(n);
    acceleration.reserve(n);
    force.reserve(n);
    radius.reserve(n);
    mass.reserve(n);
    inv_mass.reserve(n);
    material.reserve(n);
    id.reserve(n);
    contacts.reserve(n);
  }

  // Keeps the particles whose keep[i] is true, in their order (an outlet took the others).
  void keep_only(const std::vector<char>& keep) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (!keep[i])
        continue;
      if (n != i)
        move_slot(i, n);
      ++n;
    }
    resize(n);
  }

  // Gives every particle a rotational state (at rest), from then on carried by add().
  void enable_rotation() {
    if (rotating_)
      return;
    rotating_ = true;
    angular_velocity.clear();
    for (std::size_t i = 0; i < size(); ++i)
      add_rotation_of(i);
  }

private:
  // Slot i's particle into slot j (j < i), every array it has.
  void move_slot(std::size_t i, std::size_t j) {
    position[j] = position[i];
    velocity[j] = velocity[i];
    acceleration[j] = acceleration[i];
    force[j] = force[i];
    radius[j] = radius[i];
    mass[j] = mass[i];
    inv_mass[j] = inv_mass[i];
    material[j] = material[i];
    id[j] = id[i];
    contacts[j] = contacts[i];
    if (!image.empty())
      image[j] = image[i];
    if (rotating_) {
      angular_velocity[j] = angular_velocity[i];
      angular_acceleration[j] = angular_acceleration[i];
      torque[j] = torque[i];
      inv_inertia[j] = inv_inertia[i];
    }
  }
  void resize(std::size_t n) {
    position.resize(n);
    velocity.resize(n);
    acceleration.resize(n);
    force.resize(n);
    radius.resize(n);
    mass.resize(n);
    inv_mass.resize(n);
    material.resize(n);
    id.resize(n);
    contacts.resize(n);
    if (!image.empty())
      image.resize(n);
    if (rotating_) {
      angular_velocity.resize(n);
      angular_acceleration.resize(n);
      torque.resize(n);
      inv_inertia.resize(n);
    }
  }
  void add_rotation_of(std::size_t i) {
    angular_velocity.push_back(Vec3::Zero());
    angular_acceleration.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    inv_inertia.push_back(1.0 / (0.4 * mass[i] * radius[i] * radius[i]));
  }
  bool rotating_ = false;
  bool any_fixed_ = false;
};

} // namespace vdem
