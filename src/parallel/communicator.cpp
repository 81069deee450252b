#include "communicator.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <mpi.h>

namespace laden::parallel {

namespace {

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

int count_of(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a message over 2 GiB");
  return static_cast<int>(bytes);
}

}  // namespace

Communicator Communicator::world() {
  Communicator c;
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (!initialised || finalised) return c;
  c.mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  return c;
}

double Communicator::max(double local) const {
  if (!mpi_) return local;
  double out = 0.0;
  check(MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "allreduce");
  return out;
}

void Communicator::max(double* values, int count) const {
  if (!mpi_) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "allreduce");
}

void Communicator::exchange(int to, const std::vector<char>& out, int from, std::vector<char>& in) const {
  if (!mpi_ || (to == rank_ && from == rank_)) {
    if (from >= 0) in = out;
    return;
  }
  check(MPI_Sendrecv(out.data(), count_of(out.size()), MPI_CHAR, to < 0 ? MPI_PROC_NULL : to, 13, in.data(),
                     count_of(in.size()), MPI_CHAR, from < 0 ? MPI_PROC_NULL : from, 13, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
        "sendrecv");
}

double Communicator::sum(double local) const {
  if (!mpi_) return local;
  double out = 0.0;
  check(MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "allreduce");
  return out;
}

void Communicator::sum(double* values, int count) const {
  if (!mpi_) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "allreduce");
}

std::uint64_t Communicator::sum(std::uint64_t local) const {
  if (!mpi_) return local;
  std::uint64_t out = 0;
  check(MPI_Allreduce(&local, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "allreduce");
  return out;
}

bool Communicator::any(bool local) const {
  if (!mpi_) return local;
  int in = local ? 1 : 0, out = 0;
  check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "allreduce");
  return out != 0;
}

std::string Communicator::first_message(const std::string& local) const {
  if (!mpi_) return local;
  int mine = local.empty() ? size_ : rank_, first = size_;
  check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "allreduce");
  if (first == size_) return {};
  std::uint64_t length = first == rank_ ? local.size() : 0;
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, first, MPI_COMM_WORLD), "broadcast");
  std::string text = first == rank_ ? local : std::string(length, '\0');
  check(MPI_Bcast(text.data(), count_of(length), MPI_CHAR, first, MPI_COMM_WORLD), "broadcast");
  return text;
}

std::vector<char> Communicator::exchange(int to, const std::vector<char>& out, int from) const {
  if (!mpi_ || (to == rank_ && from == rank_)) return from < 0 ? std::vector<char>{} : out;
  if (to < 0) to = MPI_PROC_NULL;
  if (from < 0) from = MPI_PROC_NULL;
  std::uint64_t out_size = out.size(), in_size = 0;
  check(MPI_Sendrecv(&out_size, 1, MPI_UINT64_T, to, 11, &in_size, 1, MPI_UINT64_T, from, 11, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
        "sendrecv");
  std::vector<char> in(in_size);
  check(MPI_Sendrecv(out.data(), count_of(out.size()), MPI_CHAR, to, 12, in.data(), count_of(in.size()), MPI_CHAR,
                     from, 12, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "sendrecv");
  return in;
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& local) const {
  if (!mpi_) return {local};
  const int n = count_of(local.size());
  std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "gather");
  std::vector<char> all;
  if (rank_ == 0) {
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = count_of(total);
      total += static_cast<std::size_t>(counts[r]);
    }
    all.resize(total);
  }
  check(MPI_Gatherv(local.data(), n, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0,
                    MPI_COMM_WORLD),
        "gatherv");
  std::vector<std::vector<char>> out;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r)
      out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return out;
}

std::vector<char> Communicator::broadcast(std::vector<char> bytes) const {
  if (!mpi_) return bytes;
  std::uint64_t length = bytes.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "broadcast");
  bytes.resize(length);
  check(MPI_Bcast(bytes.data(), count_of(length), MPI_CHAR, 0, MPI_COMM_WORLD), "broadcast");
  return bytes;
}

void Communicator::barrier() const {
  if (mpi_) check(MPI_Barrier(MPI_COMM_WORLD), "barrier");
}

}  // namespace laden::parallel
