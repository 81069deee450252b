#include "agreed_failure.hpp"

#include <string>

#include "errors.hpp"

namespace laden::parallel {

void agree_on_numerical_failure(const Communicator& comm, const std::function<void()>& check) {
  if (!comm.distributed()) return check();
  std::string mine;
  try {
    check();
  } catch (const NumericalError& e) {
    mine = e.what();
  }
  const std::string first = comm.first_message(mine);
  if (!first.empty()) throw NumericalError(first);
}

}  // namespace laden::parallel
