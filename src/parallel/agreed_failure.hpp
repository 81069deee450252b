// A numerical failure agreed by every rank: each runs its check, and when it
// throws NumericalError on some rank, every rank throws the message of the
// lowest such rank, so all of them stop at the same step with exit 3 and no
// rank waits for the others (collective; on one rank, the check alone).
#pragma once
#include <functional>

#include "communicator.hpp"

namespace laden::parallel {

void agree_on_numerical_failure(const Communicator& comm, const std::function<void()>& check);

}  // namespace laden::parallel
