#include "contact_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::dem {

namespace {

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k ? ", \"" : "\"") + names[k] + "\"";
  return out;
}

}  // namespace

template <class Model>
const std::string& ModelRegistry<Model>::doc(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.doc;
  throw std::logic_error("ModelRegistry::doc: unknown name " + name);
}

template <class Model>
Model ModelRegistry<Model>::make(const std::string& what, const std::string& name, const ContactInputs& in) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.factory(in);
  throw InputError(fmt::format("{}: unknown model \"{}\"; expected one of {}", what, name, quoted_list(names())));
}

template class ModelRegistry<NormalVariant>;
template class ModelRegistry<DampingVariant>;
template class ModelRegistry<TangentialVariant>;

ModelRegistry<NormalVariant> normal_models() {
  ModelRegistry<NormalVariant> r;
  r.add("linear", "Hooke spring F_n = kn delta (linear spring-dashpot with a damping model)",
        [](const ContactInputs& in) { return NormalVariant{LinearSpringNormal{*in.kn}}; });
  return r;
}

ModelRegistry<DampingVariant> damping_models() {
  ModelRegistry<DampingVariant> r;
  r.add("restitution", "dashpot c = 2 zeta sqrt(kn m_eff) giving the restitution coefficient e to every contact",
        [](const ContactInputs& in) { return DampingVariant{RestitutionDamping{in.restitution}}; });
  r.add("viscous", "dashpot c = m_eff gamma_n (LAMMPS gran/hooke convention)",
        [](const ContactInputs& in) { return DampingVariant{ViscousDamping{in.gamma_n}}; });
  r.add("none", "no normal dissipation (elastic contacts)",
        [](const ContactInputs&) { return DampingVariant{NoDamping{}}; });
  return r;
}

ModelRegistry<TangentialVariant> tangential_models() {
  ModelRegistry<TangentialVariant> r;
  r.add("linear_coulomb", "linear spring on the stored tangential displacement, Coulomb limit mu |F_n|",
        [](const ContactInputs& in) {
          return TangentialVariant{LinearCoulombTangential{in.kt.value_or(2.0 / 7.0 * *in.kn),
                                                           in.tangential_damping_ratio}};
        });
  r.add("frictionless", "no tangential force",
        [](const ContactInputs&) { return TangentialVariant{Frictionless{}}; });
  return r;
}

double ContactModel::normal_stiffness() const {
  return std::visit([](const auto& nm) { return nm.stiffness(); }, normal);
}

double ContactModel::contact_time() const {
  const double omega0 = std::sqrt(normal_stiffness() / reference_mass);
  const double omega = std::visit([&](const auto& d) { return d.damped_frequency(omega0); }, damping);
  return omega > 0.0 ? std::numbers::pi / omega : std::numbers::pi / omega0;
}

ContactModel make_contact_model(const std::string& normal, const std::string& damping,
                                const std::string& tangential, const ContactInputs& given) {
  if (!(given.reference_mass > 0.0)) throw std::invalid_argument("make_contact_model: reference_mass must be > 0");
  ContactInputs in = given;
  ContactModel model;
  model.normal_name = normal;
  model.damping_name = damping;
  model.tangential_name = tangential;
  model.reference_mass = in.reference_mass;
  model.damping = damping_models().make("dem.damping_model", damping, in);
  if (in.kn && in.collision_time)
    throw InputError("dem.kn and dem.collision_time: give one of them, not both (kn is derived from collision_time)");
  if (!in.kn && !in.collision_time)
    throw InputError("dem.kn: missing; expected dem.kn (N/m) or dem.collision_time (s)");
  if (in.collision_time) {
    // omega_damped = pi / t_c for the reference pair; kn = m_ref omega0^2.
    const double omega = std::numbers::pi / *in.collision_time;
    const double omega0 = std::visit([&](const auto& d) { return d.undamped_frequency(omega); }, model.damping);
    in.kn = in.reference_mass * omega0 * omega0;
  }
  model.normal = normal_models().make("dem.normal_model", normal, in);
  model.tangential = tangential_models().make("dem.tangential_model", tangential, in);
  const double omega0 = std::sqrt(*in.kn / in.reference_mass);
  const double omega = std::visit([&](const auto& d) { return d.damped_frequency(omega0); }, model.damping);
  if (!(omega > 0.0))
    throw InputError(fmt::format("dem.gamma_n: {} 1/s overdamps the reference contact; expected below 2 sqrt(kn/m_eff) "
                                 "= {} 1/s",
                                 in.gamma_n, 2.0 * omega0));
  return model;
}

}  // namespace laden::dem
