// parallel.*: how the ranks of an MPI run split the domain (parallel_setup.hpp).
#include "case_keys.hpp"

namespace laden::run {

void declare_parallel_keys(Schema& schema) {
  schema.vec3("parallel.processors", Vec3{},
              "ranks along x, y, z under mpirun (their product is the rank count); [0, 0, 0]: chosen for the least "
              "sub-domain surface, as LAMMPS's processors * * *");
}

}  // namespace laden::run
