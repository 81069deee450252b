// A contact law composed of independent sub-models (normal, damping,
// tangential), each chosen by name from a small registry. An unknown name is an
// InputError that lists the valid names. The pair loops dispatch once per step
// on the composition (visit), so the per-pair function stays inlined.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "contact_laws.hpp"

namespace laden::dem {

// Numbers a contact law may be built from (SI units).
struct ContactInputs {
  std::optional<double> kn;              // normal stiffness, N/m
  std::optional<double> collision_time;  // t_c of the reference pair, s (kn derived from it)
  double restitution = 0.5;              // e, for the "restitution" damping
  double gamma_n = 0.0;                  // 1/s, for the "viscous" damping
  std::optional<double> kt;              // tangential stiffness; default 2/7 kn
  double tangential_damping_ratio = 0.5; // c_t / c_n
  double reference_mass = 0.0;           // effective mass of the reference pair, kg
};

using NormalVariant = std::variant<LinearSpringNormal>;
using DampingVariant = std::variant<NoDamping, ViscousDamping, RestitutionDamping>;
using TangentialVariant = std::variant<Frictionless, LinearCoulombTangential>;

// Name -> factory, in registration order. Made by a function, not a global.
template <class Model>
class ModelRegistry {
 public:
  using Factory = std::function<Model(const ContactInputs&)>;
  void add(std::string name, std::string doc, Factory factory) {
    entries_.push_back({std::move(name), std::move(doc), std::move(factory)});
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
  }
  const std::string& doc(const std::string& name) const;
  // Throws InputError "<what>: unknown model "x"; expected one of ..." .
  Model make(const std::string& what, const std::string& name, const ContactInputs& in) const;

 private:
  struct Entry {
    std::string name, doc;
    Factory factory;
  };
  std::vector<Entry> entries_;
};

// The damping and stiffness a contact law needs only once the normal model
// and damping are known: kn is given, or derived from the collision time.
ModelRegistry<DampingVariant> damping_models();
ModelRegistry<TangentialVariant> tangential_models();
// Normal models receive inputs whose kn is already resolved.
ModelRegistry<NormalVariant> normal_models();

struct ContactModel {
  std::string normal_name, damping_name, tangential_name;
  NormalVariant normal;
  DampingVariant damping;
  TangentialVariant tangential;
  double reference_mass = 0.0;

  // Contact time of the reference pair (two reference spheres), s.
  double contact_time() const;
  double normal_stiffness() const;

  template <class F> decltype(auto) visit(F&& f) const {
    return std::visit([&](const auto& nm, const auto& dm, const auto& tm) -> decltype(auto) { return f(nm, dm, tm); },
                      normal, damping, tangential);
  }
};

// Builds the composition. InputError on an unknown name, on kn and
// collision_time both given or both missing, or an overdamped contact.
ContactModel make_contact_model(const std::string& normal, const std::string& damping,
                                const std::string& tangential, const ContactInputs& inputs);

}  // namespace laden::dem
