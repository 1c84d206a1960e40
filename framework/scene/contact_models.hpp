#pragma once
// The contact models a scene declares, built from its parameters: one for particle pairs and one
// for particle-wall contacts, of the same type. with_contact_models is the one place where the
// scene's choice of laws becomes a type; everything downstream (the step check, the collision
// times, the contact loops) is written once against the contact-law interface.
#include "contact/contact_law.hpp"
#include "contact/hertz.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "contact/per_material_pair.hpp"
#include "contact/tangential.hpp"
#include "scene/material_pairs.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace vdem {

// The plain models: one law of each kind, the same for every contact. A scene whose contacts
// all have the same laws (one material, or materials alike) gets one of these, so the contact
// loops hold the laws themselves and look at no materials (a table lookup per contact cost the
// one-material settling bed about 20 %). Other scenes get the tables below.
using LsdModel = ContactModel<LinearSpringDashpot>;
using HertzModel = ContactModel<Hertz>;
using LsdFrictionModel = ContactModel<LinearSpringDashpot, LinearTangential>;
using HertzMindlinModel = ContactModel<Hertz, MindlinTangential>;
using LsdFrictionRollingModel =
    ContactModel<LinearSpringDashpot, LinearTangential, RollingResistance>;
using HertzMindlinRollingModel = ContactModel<Hertz, MindlinTangential, RollingResistance>;

// The table model of a plain model: each law of it per pair of materials.
template <class Plain> struct TableOf;
template <class N> struct TableOf<ContactModel<N, NoTangential, NoRolling>> {
  using type = ContactModel<PerMaterialPair<N>>;
  static type make(const std::vector<ContactModel<N>>& m, int stride) {
    std::vector<N> normal;
    for (const auto& x : m)
      normal.push_back(x.normal);
    return {PerMaterialPair<N>(std::move(normal), stride)};
  }
};
template <class N, class T> struct TableOf<ContactModel<N, T, NoRolling>> {
  using type = ContactModel<PerMaterialPair<N>, PerMaterialPairTangential<T>>;
  static type make(const std::vector<ContactModel<N, T>>& m, int stride) {
    std::vector<N> normal;
    std::vector<T> tangential;
    for (const auto& x : m) {
      normal.push_back(x.normal);
      tangential.push_back(x.tangential);
    }
    return {PerMaterialPair<N>(std::move(normal), stride),
            PerMaterialPairTangential<T>(std::move(tangential), stride)};
  }
};
template <class N, class T, class R> struct TableOf<ContactModel<N, T, R>> {
  using type =
      ContactModel<PerMaterialPair<N>, PerMaterialPairTangential<T>, PerMaterialPairTangential<R>>;
  static type make(const std::vector<ContactModel<N, T, R>>& m, int stride) {
    std::vector<N> normal;
    std::vector<T> tangential;
    std::vector<R> rolling;
    for (const auto& x : m) {
      normal.push_back(x.normal);
      tangential.push_back(x.tangential);
      rolling.push_back(x.rolling);
    }
    return {PerMaterialPair<N>(std::move(normal), stride),
            PerMaterialPairTangential<T>(std::move(tangential), stride),
            PerMaterialPairTangential<R>(std::move(rolling), stride)};
  }
};
template <class Plain> using TableModel = typename TableOf<Plain>::type;
using LsdTableModel = TableModel<LsdModel>;
using HertzTableModel = TableModel<HertzModel>;
using LsdFrictionTableModel = TableModel<LsdFrictionModel>;
using HertzMindlinTableModel = TableModel<HertzMindlinModel>;
using LsdFrictionRollingTableModel = TableModel<LsdFrictionRollingModel>;
using HertzMindlinRollingTableModel = TableModel<HertzMindlinRollingModel>;

// The law of one contact, from a plain law or a table.
template <class Law> const Law& law_for(const Law& law, const PairProperties&) {
  return law;
}
template <class Law> const Law& law_for(const MaterialTable<Law>& t, const PairProperties& pp) {
  return t.of(pp);
}

template <class Model> struct SceneContactModels {
  Model pair; // indexed by both materials
  Model wall; // indexed by the particle's material
};

// The plain model of every pair of materials (a * materials + b) and of every material against
// the walls, each made by make(parameters, material a, material b or kWallMaterial).
template <class Plain> struct ModelsPerMaterial {
  std::vector<Plain> pair, wall;
  int materials = 0;
  bool uniform() const {
    const auto alike = [](const std::vector<Plain>& v) {
      for (const Plain& m : v)
        if (!(m == v.front()))
          return false;
      return true;
    };
    return alike(pair) && alike(wall);
  }
  SceneContactModels<TableModel<Plain>> tables() const {
    return {TableOf<Plain>::make(pair, materials), TableOf<Plain>::make(wall, 1)};
  }
};
template <class Plain, class Make>
ModelsPerMaterial<Plain> models_per_material(const Scene& scene, Make make) {
  ModelsPerMaterial<Plain> out;
  out.materials = static_cast<int>(scene.materials.size());
  for (int a = 0; a < out.materials; ++a) {
    for (int b = 0; b < out.materials; ++b)
      out.pair.push_back(make(pair_parameters(scene, a, b), a, b));
    out.wall.push_back(make(wall_parameters(scene, a), a, kWallMaterial));
  }
  return out;
}

inline LinearSpringDashpot lsd_law(const Scene& scene, const PairContactParameters& p) {
  return LinearSpringDashpot::from_restitution(p.k_n, p.e_n, scene.contact.end_of_contact);
}
inline double hertz_estar(const Scene& scene, int a, int b) {
  const ContactSpec& c = scene.contact;
  const Material& ma = scene.materials[static_cast<std::size_t>(a)];
  if (b == kWallMaterial)
    return effective_modulus(ma.youngs_modulus, ma.poisson_ratio, c.wall_youngs_modulus,
                             c.wall_poisson_ratio);
  const Material& mb = scene.materials[static_cast<std::size_t>(b)];
  return effective_modulus(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus,
                           mb.poisson_ratio);
}
inline Hertz hertz_law(const Scene& scene, const PairContactParameters& p, int a, int b) {
  return Hertz{hertz_estar(scene, a, b), Hertz::damping_factor_from_restitution(p.e_n),
               scene.contact.end_of_contact};
}
inline double friction_of(const Scene& scene, int b) {
  return b == kWallMaterial ? scene.contact.tangential.wall_friction()
                            : scene.contact.tangential.friction;
}
inline LinearTangential linear_tangential(const Scene& scene, const LinearSpringDashpot& n, int b) {
  const TangentialSpec& t = scene.contact.tangential;
  const double k_t = std::isnan(t.k_t) ? t.k_t_ratio * n.k_n : t.k_t;
  return {k_t, t.damping * n.two_zeta_sqrt_k, friction_of(scene, b), k_t / n.k_n};
}
inline MindlinTangential mindlin_tangential(const Scene& scene, const Hertz& n, int a, int b) {
  const ContactSpec& c = scene.contact;
  const Material& ma = scene.materials[static_cast<std::size_t>(a)];
  const double gstar =
      b == kWallMaterial
          ? effective_shear_modulus(ma.youngs_modulus, ma.poisson_ratio, c.wall_youngs_modulus,
                                    c.wall_poisson_ratio)
          : effective_shear_modulus(ma.youngs_modulus, ma.poisson_ratio,
                                    scene.materials[static_cast<std::size_t>(b)].youngs_modulus,
                                    scene.materials[static_cast<std::size_t>(b)].poisson_ratio);
  return {gstar, n.damping_factor, friction_of(scene, b), 8.0 * gstar / (2.0 * n.estar)};
}

inline RollingResistance rolling_resistance(const Scene& scene, double k_n, double estar, int b) {
  const RollingSpec& r = scene.contact.rolling;
  return {r.law == RollingLaw::Epsd ? RollingKind::Epsd : RollingKind::ConstantTorque,
          b == kWallMaterial ? r.wall_friction() : r.friction, r.damping, k_n, estar};
}

// Frictionless tables of the scene's normal law (whatever its tangential law), for tests and
// tools that look at the normal laws per pair.
inline SceneContactModels<LsdTableModel> lsd_models(const Scene& scene) {
  return models_per_material<LsdModel>(scene, [&](const PairContactParameters& p, int,
                                                  int) { return LsdModel{lsd_law(scene, p)}; })
      .tables();
}
inline SceneContactModels<HertzTableModel> hertz_models(const Scene& scene) {
  return models_per_material<HertzModel>(scene,
                                         [&](const PairContactParameters& p, int a, int b) {
                                           return HertzModel{hertz_law(scene, p, a, b)};
                                         })
      .tables();
}

// Calls f(SceneContactModels<Model>) with the plain models where every pair of materials has the
// same laws (and every material the same against the walls), else with the tables; f returns
// the same type for all.
template <class Plain, class F>
decltype(auto) with_plain_or_tables(ModelsPerMaterial<Plain> m, F&& f) {
  if (m.uniform())
    return f(SceneContactModels<Plain>{m.pair.front(), m.wall.front()});
  return f(m.tables());
}

template <class F> decltype(auto) with_contact_models(const Scene& scene, F&& f) {
  const TangentialLaw t = scene.contact.tangential.law;
  const bool rolls = scene.contact.rolling.law != RollingLaw::None;
  if (scene.contact.law == NormalLaw::Hertz) {
    if (t == TangentialLaw::Mindlin && rolls)
      return with_plain_or_tables(models_per_material<HertzMindlinRollingModel>(
                                      scene,
                                      [&](const PairContactParameters& p, int a, int b) {
                                        const Hertz n = hertz_law(scene, p, a, b);
                                        return HertzMindlinRollingModel{
                                            n, mindlin_tangential(scene, n, a, b),
                                            rolling_resistance(scene, 0.0, n.estar, b)};
                                      }),
                                  f);
    if (t == TangentialLaw::Mindlin)
      return with_plain_or_tables(
          models_per_material<HertzMindlinModel>(
              scene,
              [&](const PairContactParameters& p, int a, int b) {
                const Hertz n = hertz_law(scene, p, a, b);
                return HertzMindlinModel{n, mindlin_tangential(scene, n, a, b)};
              }),
          f);
    return with_plain_or_tables(
        models_per_material<HertzModel>(scene,
                                        [&](const PairContactParameters& p, int a, int b) {
                                          return HertzModel{hertz_law(scene, p, a, b)};
                                        }),
        f);
  }
  if (t == TangentialLaw::Linear && rolls)
    return with_plain_or_tables(models_per_material<LsdFrictionRollingModel>(
                                    scene,
                                    [&](const PairContactParameters& p, int, int b) {
                                      const LinearSpringDashpot n = lsd_law(scene, p);
                                      return LsdFrictionRollingModel{
                                          n, linear_tangential(scene, n, b),
                                          rolling_resistance(scene, n.k_n, 0.0, b)};
                                    }),
                                f);
  if (t == TangentialLaw::Linear)
    return with_plain_or_tables(models_per_material<LsdFrictionModel>(
                                    scene,
                                    [&](const PairContactParameters& p, int, int b) {
                                      const LinearSpringDashpot n = lsd_law(scene, p);
                                      return LsdFrictionModel{n, linear_tangential(scene, n, b)};
                                    }),
                                f);
  return with_plain_or_tables(
      models_per_material<LsdModel>(scene, [&](const PairContactParameters& p, int,
                                               int) { return LsdModel{lsd_law(scene, p)}; }),
      f);
}

} // namespace vdem
