// MPI for the lifetime of the program: initialised when the program was
// started by a process manager (mpirun / srun set OMPI_COMM_WORLD_SIZE,
// PMI_SIZE or PMIX_RANK), otherwise not at all, so a plain `laden run` needs
// no MPI runtime and stays one rank.
#pragma once

namespace laden::parallel {

class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return active_; }
  // Ends every rank with this exit code (a failure that the other ranks may
  // not reach: they would otherwise wait for it in a collective).
  [[noreturn]] static void abort(int exit_code);

 private:
  bool active_ = false;
};

bool launched_by_mpi();

}  // namespace laden::parallel
