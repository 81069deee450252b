// The ranks of a run and the few collective operations the decomposed solvers
// need, over MPI (Debian's OpenMPI). A Communicator made without MPI is one
// rank: every operation returns its input, so the serial build path and the
// one-rank run are the same code. Calls come from one thread (the OpenMP
// master; MPI_THREAD_FUNNELED).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace laden::parallel {

class Communicator {
 public:
  Communicator() = default;  // one rank, no MPI
  static Communicator world();  // MPI_COMM_WORLD when MPI is initialised, else one rank

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  bool mpi() const { return mpi_; }  // started under mpirun (also at one rank)

  double max(double local) const;
  // Element-wise maximum over the ranks, in place (one message for several values).
  void max(double* values, int count) const;
  double sum(double local) const;
  std::uint64_t sum(std::uint64_t local) const;
  void sum(double* values, int count) const;  // element-wise, in place
  bool any(bool local) const;
  // The message of the lowest rank that has one (empty on every rank when none has).
  std::string first_message(const std::string& local) const;

  // Sends `out` to rank `to` while receiving from rank `from` (both may be
  // this rank: then the bytes are copied; -1: no such rank, nothing sent or
  // received).
  std::vector<char> exchange(int to, const std::vector<char>& out, int from) const;
  // The same with both sizes known to both sides (one message, no size
  // exchange): `in` must hold exactly what `from` sends.
  void exchange(int to, const std::vector<char>& out, int from, std::vector<char>& in) const;
  // Every rank's bytes at rank 0, in rank order (empty elsewhere).
  std::vector<std::vector<char>> gather(const std::vector<char>& local) const;
  // Rank 0's bytes on every rank.
  std::vector<char> broadcast(std::vector<char> bytes) const;
  void barrier() const;

 private:
  bool mpi_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace laden::parallel
