// The paper's transfer grid for the fluid fraction of FVM cells (section
// "Mesh-based model", after Bluhm-Drenhaus 2010): each cell is split into
// n x n x n sub-cells (default 40, fvm.subcells); a sub-cell whose centre lies
// inside a sphere is marked, and eps = 1 - marked / n^3. A sphere crossing a
// cell face is thereby split between the cells in proportion to its volume
// on each side; overlapping spheres mark a sub-cell once.
//
// Only the sub-cells under each sphere's bounding box are visited, one row of
// sub-cells at a time: the chord of the row is computed, and the run of
// sub-cells it covers is set as a bit mask in that cell's sub-cell bitmap.
// Bitmaps exist only for cells a sphere touches. Periodic axes wrap; on a
// bounded axis the part of a sphere outside the box is dropped. Spheres are
// marked in parallel (OpenMP, atomic OR into the bitmaps, allocated first in
// a serial pass), so the result does not depend on the thread count.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vec3.hpp"

namespace laden::coupling {

class PorosityTransferGrid {
 public:
  PorosityTransferGrid(Vec3 lo, Vec3 hi, std::array<int, 3> cells, std::array<bool, 3> periodic,
                       int subcells_per_axis = 40);

  // Fluid fraction per cell (compact, x fastest) for spheres of the given
  // centres and radii.
  void compute(std::span<const Vec3> centres, std::span<const double> radii, std::vector<double>& fluid_fraction);

  // Marked sub-cells per cell of the last compute().
  const std::vector<std::uint32_t>& marked() const { return marked_; }
  double subcell_volume() const { return subcell_volume_; }
  int subcells_per_axis() const { return n_; }
  std::size_t cell_count() const { return std::size_t(cells_[0]) * cells_[1] * cells_[2]; }
  std::size_t cell_id(int i, int j, int k) const { return (std::size_t(k) * cells_[1] + j) * cells_[0] + i; }

 private:
  struct SphereBox {
    Vec3 centre;       // wrapped into the box on periodic axes
    double radius;
    std::int64_t first[3], last[3];  // sub-cell index range (unwrapped on periodic axes)
    bool empty;
  };
  SphereBox sphere_box(const Vec3& centre, double radius) const;
  void allocate_cells(const SphereBox& box);
  std::uint64_t* row_bits(std::size_t cell, int sy, int sz);  // the cell's bitmap must exist
  template <bool atomic>
  void mark_sphere(const SphereBox& box);
  template <bool atomic>
  void mark_run(std::int64_t gx0, std::int64_t gx1, int cy, int sy, int cz, int sz);

  Vec3 lo_;
  std::array<double, 3> sub_;  // sub-cell size per axis
  std::array<int, 3> cells_;
  std::array<bool, 3> periodic_;
  int n_;
  int words_per_row_;
  std::size_t words_per_cell_;
  double subcell_volume_;
  std::vector<std::int32_t> block_of_cell_;  // -1: no bitmap yet
  std::vector<std::size_t> touched_;         // cells with a bitmap, in order of first touch
  std::vector<std::uint64_t> pool_;          // bitmaps of the touched cells
  std::vector<std::uint32_t> marked_;
  std::vector<SphereBox> boxes_;
};

}  // namespace laden::coupling
