#include "parallel_setup.hpp"

#include <cmath>

#include <fmt/format.h>

namespace laden::run {

std::optional<dem::Decomposition> decomposition_from_config(const Config& config, const Domain& domain) {
  const parallel::Communicator comm = parallel::Communicator::world();
  if (!comm.mpi()) return std::nullopt;
  const Vec3 given = config.vec3("parallel.processors");
  std::array<int, 3> counts{};
  if (given == Vec3{}) {
    counts = parallel::RankGrid::choose(comm.size(), domain.lo, domain.hi, domain.dimension);
  } else {
    const double v[3] = {given.x, given.y, given.z};
    for (int a = 0; a < 3; ++a) {
      if (!(v[a] >= 1.0) || v[a] != std::floor(v[a]) || v[a] > 1e6)
        config.fail("parallel.processors", "three whole numbers of ranks, each at least 1 (or [0, 0, 0])");
      counts[a] = static_cast<int>(v[a]);
    }
    if (counts[0] * counts[1] * counts[2] != comm.size())
      config.fail("parallel.processors",
                  fmt::format("ranks whose product is the {} ranks mpirun started (got {} x {} x {} = {})", comm.size(),
                              counts[0], counts[1], counts[2], counts[0] * counts[1] * counts[2]));
    if (domain.dimension < 3 && counts[2] != 1)
      config.fail("parallel.processors", "1 rank along z in a 2D case");
  }
  const std::array<bool, 3> periodic{domain.periodic[0], domain.periodic[1], domain.periodic[2]};
  return dem::Decomposition{comm, parallel::RankGrid(counts, domain.lo, domain.hi, periodic, comm.rank()),
                            static_cast<std::uint64_t>(config.integer("parallel.balance_interval"))};
}

}  // namespace laden::run
