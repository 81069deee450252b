// Error kinds a user can cause, each mapped to the program's exit code.
#pragma once
#include <stdexcept>
#include <string>

namespace laden {

// Bad input: case file, override or command line. The message names the
// source (file and line, or "--set"), the key, the value and what was expected.
struct InputError : std::runtime_error {
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A run that failed numerically: NaN, a particle leaving the domain, too many
// contacts, density blow-up. The message names the time, the item and the quantity.
struct NumericalError : std::runtime_error {
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

namespace exit_code {
inline constexpr int ok = 0;
inline constexpr int internal = 1;
inline constexpr int bad_input = 2;
inline constexpr int numerical_failure = 3;
}  // namespace exit_code

}  // namespace laden
