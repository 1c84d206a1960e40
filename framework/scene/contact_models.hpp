#pragma once
// The contact models a scene declares, built from its parameters: one for particle pairs and one
// for particle-wall contacts, of the same type. with_contact_models is the one place where the
// scene's choice of law becomes a type; everything downstream (the step check, the collision
// times, the contact loops) is written once against the contact-law interface.
#include "contact/contact_law.hpp"
#include "contact/hertz.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "scene/scene.hpp"

namespace vdem {

using LsdModel = ContactModel<LinearSpringDashpot>;
using HertzModel = ContactModel<Hertz>;

template <class Model> struct SceneContactModels {
  Model pair;
  Model wall;
};

inline SceneContactModels<LsdModel> lsd_models(const Scene& scene) {
  const ContactSpec& c = scene.contact;
  return {{LinearSpringDashpot::from_restitution(c.k_n, c.e_n, c.end_of_contact)},
          {LinearSpringDashpot::from_restitution(c.k_n_wall, c.e_n_wall, c.end_of_contact)}};
}

inline SceneContactModels<HertzModel> hertz_models(const Scene& scene) {
  const ContactSpec& c = scene.contact;
  const auto& mats = scene.materials;
  const int nm = static_cast<int>(mats.size());
  Hertz pair{{}, nm, Hertz::damping_factor_from_restitution(c.e_n), c.end_of_contact};
  Hertz wall{{}, 1, Hertz::damping_factor_from_restitution(c.e_n_wall), c.end_of_contact};
  for (const Material& a : mats) {
    for (const Material& b : mats)
      pair.estar.push_back(
          effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio));
    wall.estar.push_back(effective_modulus(a.youngs_modulus, a.poisson_ratio, c.wall_youngs_modulus,
                                           c.wall_poisson_ratio));
  }
  return {{pair}, {wall}};
}

// Calls f(SceneContactModels<Model>) with the scene's models; f returns the same type for all.
template <class F> decltype(auto) with_contact_models(const Scene& scene, F&& f) {
  switch (scene.contact.law) {
  case NormalLaw::Hertz:
    return f(hertz_models(scene));
  case NormalLaw::LinearSpringDashpot:
    break;
  }
  return f(lsd_models(scene));
}

} // namespace vdem
