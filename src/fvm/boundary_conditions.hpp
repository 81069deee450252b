// Ghost layers that impose the box-face conditions (periodic, no-slip with a
// wall velocity, free-slip, open = fixed pressure) on the padded fields.
// Faces are filled axis after axis over the whole padded extent, so edges
// and corners take consistent values.
#pragma once
#include <array>
#include <vector>

#include "grid.hpp"

namespace laden::fvm {

enum class ScalarGhost {
  mirror,    // zero normal gradient at every non-periodic face (eps, sources)
  pressure,  // zero gradient at walls, the face's fixed pressure at open faces
  increment  // zero gradient at walls, zero at open faces (pressure increment)
};

void fill_scalar_ghosts(const Grid& grid, std::vector<double>& field, ScalarGhost kind);

// Velocity component a on the faces normal to a. On a bounded axis the
// boundary faces themselves are set too: 0 at walls; open faces keep their value.
void fill_velocity_ghosts(const Grid& grid, std::array<std::vector<double>, 3>& velocity);

}  // namespace laden::fvm
