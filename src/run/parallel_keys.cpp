// parallel.*: how the ranks of an MPI run split the domain (parallel_setup.hpp).
#include "case_keys.hpp"

namespace laden::run {

void declare_parallel_keys(Schema& schema) {
  schema.vec3("parallel.processors", Vec3{},
              "ranks along x, y, z under mpirun (their product is the rank count); [0, 0, 0]: chosen for the least "
              "sub-domain surface, as LAMMPS's processors * * *");
  schema.integer("parallel.balance_interval", 0,
                 "DEM steps between load balances (cut planes moved so each slab of ranks has the same work: "
                 "spheres and their candidate pairs), checked at neighbour rebuilds; 0: never")
      .range(0, 1000000000);
}

}  // namespace laden::run
