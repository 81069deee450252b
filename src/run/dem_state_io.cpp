#include "dem_state_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <type_traits>

#include <fmt/format.h>

#include "dem_setup.hpp"
#include "errors.hpp"
#include "point_frame.hpp"
#include "vtk_writer.hpp"

namespace laden::run {


namespace {

template <class T> struct is_vector : std::false_type {};
template <class T> struct is_vector<std::vector<T>> : std::true_type {};

struct StateWriter {
  io::CheckpointWriter& out;
  template <class T> void operator()(T& v) {
    if constexpr (is_vector<T>::value)
      out.array(v);
    else
      out.value(v);
  }
};

struct StateReader {
  io::CheckpointReader& in;
  template <class T> void operator()(T& v) {
    if constexpr (is_vector<T>::value)
      v = in.array<typename T::value_type>();
    else
      v = in.value<T>();
  }
};

}  // namespace

void save_dem_state(io::CheckpointWriter& out, const dem::DemSolver& solver) {
  out.tag("dem");
  out.value<std::uint64_t>(solver.particles().size());
  out.value<std::uint64_t>(solver.clumps().count());
  // visit_state only reads through the writer; the solver is not changed.
  StateWriter writer{out};
  const_cast<dem::DemSolver&>(solver).visit_state(writer);
  out.tag("dem-end");
}

namespace {

// Spheres of the case over all ranks (collective).
std::uint64_t gathered_count(const dem::DemSolver& solver) {
  const auto* exchange = solver.exchange();
  const std::uint64_t mine = solver.particles().owned();
  return exchange ? exchange->comm().sum(mine) : mine;
}

}  // namespace

void save_gathered_dem_state(io::CheckpointWriter& out, const dem::DemSolver& solver, const dem::ParticleStore& spheres) {
  out.tag("dem-gathered");
  out.value(solver.time());
  out.value<std::uint64_t>(solver.step_count());
  out.value<std::uint64_t>(spheres.owned());
  const_cast<dem::ParticleStore&>(spheres).visit_sphere_arrays([&](auto& field) { out.array(field); });
  const dem::ContactRecords records = solver.gathered_records();
  out.array(records.pairs);
  out.array(records.walls);
}

void load_gathered_dem_state(io::CheckpointReader& in, dem::DemSolver& solver) {
  in.tag("dem-gathered");
  const auto time = in.value<double>();
  const auto steps = in.value<std::uint64_t>();
  const auto count = in.value<std::uint64_t>();
  dem::ParticleStore spheres;
  spheres.visit_sphere_arrays([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    field = in.array<T>();
  });
  dem::ContactRecords records;
  records.pairs = in.array<dem::PairRecord>();
  records.walls = in.array<dem::WallRecord>();
  if (spheres.position.size() != count)
    throw InputError(fmt::format("checkpoint: {} spheres in the DEM state, {} announced; expected a checkpoint this "
                                 "program wrote",
                                 spheres.position.size(), count));
  spheres.set_owned(spheres.position.size());
  spheres.require_consistent(0);
  if (count != gathered_count(solver))
    throw InputError(fmt::format("checkpoint: {} spheres, the case has {}; expected a checkpoint of this case",
                                 count, gathered_count(solver)));
  for (std::size_t i = 1; i < spheres.owned(); ++i)
    if (!(spheres.id[i - 1] < spheres.id[i]))
      throw InputError("checkpoint: the DEM spheres are not ordered by id; expected a checkpoint this program wrote");
  for (const auto& r : records.walls)
    if (r.wall >= solver.domain().walls.size())
      throw InputError("checkpoint: a contact with a wall beyond the walls; expected a checkpoint this program wrote");
  if (!(time >= 0.0) || !std::isfinite(time))
    throw InputError("checkpoint: a DEM time that is not a finite, non-negative number");
  records.sort_unique();
  solver.restore_gathered(std::move(spheres), records, time, steps);
}

void load_dem_state(io::CheckpointReader& in, dem::DemSolver& solver) {
  in.tag("dem");
  const auto spheres = in.value<std::uint64_t>();
  const auto clumps = in.value<std::uint64_t>();
  const bool poured = solver.pours() && spheres >= solver.particles().size();
  if ((spheres != solver.particles().size() && !poured) || clumps != solver.clumps().count())
    throw InputError(fmt::format("checkpoint: {} spheres in {} clumps, but the case makes {} spheres in {} clumps; "
                                 "expected a checkpoint of this case",
                                 spheres, clumps, solver.particles().size(), solver.clumps().count()));
  StateReader reader{in};
  solver.visit_state(reader);
  solver.require_consistent_state();
  in.tag("dem-end");
}

void write_spheres_csv(const std::filesystem::path& file, const dem::ParticleStore& p) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  std::vector<std::size_t> order(p.owned());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  out << "id,x,y,z,d,vx,vy,vz,density\n";
  std::string line;
  for (std::size_t i : order) {
    const Vec3 &x = p.position[i], &v = p.velocity[i];
    line = fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", p.id[i], x.x, x.y, x.z,
                       2.0 * p.radius[i], v.x, v.y, v.z, p.density[i]);
    out << line;
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

FrameFile write_dem_frame(io::OutputDir& out, int frame, const dem::ParticleStore& p, io::VtkFormat format,
                          const parallel::Communicator* comm) {
  const std::size_t n = p.owned();
  std::vector<Vec3> points(p.position.begin(), p.position.begin() + n);
  std::vector<io::ScalarField> scalars{{"radius", {}}, {"id", {}}, {"clump", {}}, {"fixed", {}}, {"speed", {}}};
  for (auto& s : scalars) s.values.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    scalars[0].values.push_back(p.radius[i]);
    scalars[1].values.push_back(static_cast<double>(p.id[i]));
    scalars[2].values.push_back(static_cast<double>(p.clump[i]));
    scalars[3].values.push_back(p.fixed[i]);
    scalars[4].values.push_back(norm(p.velocity[i]));
  }
  std::vector<io::VectorField> vectors{{"velocity", {p.velocity.begin(), p.velocity.begin() + n}},
                                       {"angular_velocity", {p.angular_velocity.begin(), p.angular_velocity.begin() + n}},
                                       {"force", {p.force.begin(), p.force.begin() + n}}};
  return write_point_frame(out, "particles", frame, comm, points, scalars, vectors, format);
}

namespace {

struct BedState {
  double kinetic_energy = 0.0, max_speed = 0.0, mean_z = 0.0, top_z = 0.0, bottom_z = 0.0, mean_velocity_z = 0.0;
};

BedState bed_state(const dem::ParticleStore& p) {
  BedState b;
  double mass = 0.0, momentum_z = 0.0;
  b.top_z = -std::numeric_limits<double>::infinity();
  b.bottom_z = std::numeric_limits<double>::infinity();
  // Member spheres carry their clump's rigid motion, so the sum over spheres
  // is also the clumps' translational plus rotational energy.
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const double speed2 = norm2(p.velocity[i]);
    b.kinetic_energy += 0.5 * p.mass[i] * speed2 + 0.5 * p.moment_of_inertia[i] * norm2(p.angular_velocity[i]);
    b.max_speed = std::max(b.max_speed, std::sqrt(speed2));
    b.mean_z += p.position[i].z;
    b.top_z = std::max(b.top_z, p.position[i].z + p.radius[i]);
    b.bottom_z = std::min(b.bottom_z, p.position[i].z - p.radius[i]);
    mass += p.mass[i];
    momentum_z += p.mass[i] * p.velocity[i].z;
  }
  if (p.owned() > 0) {
    b.mean_z /= static_cast<double>(p.owned());
    b.mean_velocity_z = momentum_z / mass;
  } else {
    b.top_z = b.bottom_z = 0.0;
  }
  return b;
}

}  // namespace

std::vector<std::string> dem_series_columns() {
  return {"kinetic_energy", "max_speed", "mean_velocity_z", "mean_z", "top_z", "bottom_z",
          "contacts", "wall_contacts", "max_overlap_ratio", "gravity_factor"};
}

std::vector<double> dem_series_values(const dem::DemSolver& solver, const dem::ParticleStore& spheres) {
  const BedState b = bed_state(spheres);
  const dem::ContactCounts c = solver.contact_counts();
  return {b.kinetic_energy, b.max_speed, b.mean_velocity_z, b.mean_z, b.top_z, b.bottom_z,
          static_cast<double>(c.pairs), static_cast<double>(c.walls), c.max_overlap_ratio,
          solver.gravity_factor()};
}

void dem_results(const dem::DemSolver& solver, const dem::ParticleStore& spheres, nlohmann::json& results) {
  const BedState b = bed_state(spheres);
  const dem::ContactCounts c = solver.contact_counts();
  const auto& model = solver.contact_model();
  results["spheres"] = spheres.owned();
  results["clumps"] = solver.clumps().count();
  results["final_kinetic_energy"] = b.kinetic_energy;
  results["final_max_speed"] = b.max_speed;
  results["bed_height"] = b.top_z - solver.domain().lo.z;
  results["mean_z"] = b.mean_z;
  results["contacts"] = c.pairs;
  results["wall_contacts"] = c.walls;
  results["max_overlap_ratio"] = c.max_overlap_ratio;
  results["dem_time_step"] = solver.time_step();
  results["contact_time"] = model.contact_time();
  results["normal_stiffness"] = model.normal_stiffness();
  results["contact_model"] = model.normal_name + " + " + model.damping_name + " + " + model.tangential_name;
  results["neighbour_list_builds"] = solver.neighbours().rebuild_count();
  results["dem_steps"] = solver.step_count();
  if (const dem::SphereExchange* exchange = solver.exchange()) {  // collective
    const auto& p = solver.particles();
    results["halo_spheres"] = exchange->comm().sum(std::uint64_t{p.size() - p.owned()});
    results["halo_exchanges_per_step"] = exchange->halo_messages();  // of rank 0, each a send and a receive
    results["largest_rank_spheres"] = exchange->comm().max(static_cast<double>(p.owned()));
    const dem::BalanceRecord& b = solver.balance_record();  // work: spheres + candidate pairs
    results["load_imbalance"] = {{"first", b.first}, {"largest", b.largest}, {"last", b.last},
                                 {"rebuilds_measured", b.measured}, {"balances", b.balances}};
  }
}



}  // namespace laden::run
