// Extra outputs of the paper's coupled cases that only the FVM side has:
//   SphereInOneCellRecord  (single_particle) the terminal velocity while the
//                          sphere lies wholly in one cell, where eps_i is the
//                          value the analytic line assumes (the paper, section
//                          "Solid particle sedimentation test");
//   LayerFractionRecord    (porous_block_settling) eps of each layer of
//                          spheres over time, profiles/layer_eps_vs_time.csv,
//                          and each layer's range (the paper: 0.778-0.929 at the
//                          top and bottom layers, 0.776-0.788 in the middle);
//   BlockVelocityRecord    (porous_block_settling) velocity_oscillation: the
//                          peak-to-peak change of the block velocity over the
//                          analysis window of steady settling, over its mean
//                          (issue 6: transfer grid against smoothed mapping).
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "grid.hpp"
#include "output_dir.hpp"
#include "sph_dem_analysis.hpp"

namespace laden::run {

class SphereInOneCellRecord {
 public:
  // After release; axis/down: gravity's axis and sign.
  void observe(const CoupledProbe& probe, const fvm::Grid& grid, int axis, double down);
  // Reads the analysis window results["window"] and adds in_cell_* keys.
  void finish(const CoupledProbe& probe, nlohmann::json& results) const;
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  std::vector<double> time_, speed_, eps_, inside_;
};

class LayerFractionRecord {
 public:
  // After release: the layers are fixed by id at the first call (rigid block).
  void observe(const CoupledProbe& probe, int axis);
  // Writes the csv (t, layer_1 .. layer_N from the bottom up) and layer_fluid_fraction_range.
  void finish(io::OutputDir& out, nlohmann::json& results, double down) const;
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  std::vector<std::vector<std::int64_t>> ids_;
  std::vector<double> time_;
  std::vector<std::vector<double>> eps_;  // per layer, per sample
};

class BlockVelocityRecord {
 public:
  // After release: the speed of the block (clump 0, or sphere 0) along gravity.
  void observe(const CoupledProbe& probe, int axis, double down);
  // Reads the analysis window results["window"]; adds velocity_oscillation and velocity_range.
  void finish(nlohmann::json& results) const;
  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  std::vector<double> time_, speed_;
};

}  // namespace laden::run
