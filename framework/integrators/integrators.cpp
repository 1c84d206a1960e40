#include "integrators/integrators.hpp"

#include <utility>

namespace vdem {

namespace {
constexpr std::pair<IntegratorKind, const char*> kIntegrators[] = {
    {IntegratorKind::SymplecticEuler, SymplecticEuler::name},
    {IntegratorKind::VelocityVerlet, VelocityVerlet::name},
    {IntegratorKind::AdamsBashforthMfix, AdamsBashforthMfix::name},
    {IntegratorKind::EventRk4, EventRk4::name},
};
} // namespace

const char* to_string(IntegratorKind k) {
  for (const auto& [kind, name] : kIntegrators)
    if (kind == k)
      return name;
  return "?";
}

std::optional<IntegratorKind> integrator_from_string(const std::string& name) {
  for (const auto& [kind, n] : kIntegrators)
    if (name == n)
      return kind;
  return std::nullopt;
}

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const auto& [kind, n] : kIntegrators)
    names.emplace_back(n);
  return names;
}

} // namespace vdem
