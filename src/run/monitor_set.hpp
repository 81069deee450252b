// The [[monitors]] of a case, owned by the simulation driver: each monitor
// writes a row of monitors/<name>.csv (first column t) when it is due, and
// finish() puts its last row and time means into summary.json:
//   results["monitors"][name] = {"kind", "interval", "samples", "t_last",
//     "last": {column: value}, "mean": {column: value}, "mean_from",
//     "mean_samples", "mean_window": [t_first, t_last], ...what the kind adds
//     (probe and line: "points")}
// with NaN (no fluid there, an empty set) as null. Means: monitor_time_mean.hpp.
//
// A monitor is due at every multiple of its interval (default
// case.series_interval, or end_time / 500 as series.csv), on the first
// observe() at or after it. The driver calls observe() once at the initial
// state and after every step (before the runner writes a checkpoint); due()
// tells it when building the fluid view is worth it.
//
// Nothing is written before the first observe(), so a case check builds a
// MonitorSet freely. A restarted run (load()) starts fresh files in its new
// output folder with the rows after the restart, as series.csv; the schedules
// and running means continue, so summary.json is that of the uninterrupted run.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "config.hpp"
#include "csv_writer.hpp"
#include "domain.hpp"
#include "fluid_fields.hpp"
#include "monitor.hpp"
#include "event_schedule.hpp"
#include "monitor_time_mean.hpp"
#include "output_dir.hpp"
#include "particle_store.hpp"

namespace laden::run {

class MonitorSet {
 public:
  // Reads and validates every [[monitors]] table (InputError naming
  // monitors[i].<key>); fluid_method is "none", "sph" or "fvm".
  MonitorSet(const Config& config, const Domain& domain, io::OutputDir& out, const std::string& fluid_method);
  ~MonitorSet();
  MonitorSet(MonitorSet&&) noexcept;

  bool empty() const { return entries_.empty(); }
  std::vector<std::string> names() const;
  // Some monitor has a row due at t.
  bool due(double t) const;
  // Writes the rows due at t. fluid: null for fluid.method = "none"; solids:
  // null for a case without spheres (the store's [0, owned) are read); walls:
  // the loads on the DEM walls, null for a case without spheres.
  void observe(double t, const FluidFields* fluid, const dem::ParticleStore* solids,
               const dem::WallLoads* walls = nullptr);
  void flush();
  // Fills results["monitors"] (nothing for a case without monitors) and flushes the files.
  void finish(nlohmann::json& results);

  void save(io::CheckpointWriter& out) const;
  // Monitors are matched by name: one the checkpoint lacks starts afresh, one
  // only the checkpoint has is dropped; a name whose kind or columns changed is an InputError.
  void load(io::CheckpointReader& in);

 private:
  struct Entry {
    std::string name, kind;
    std::unique_ptr<Monitor> monitor;
    std::vector<std::string> columns;
    EventSchedule schedule;
    double mean_from = 0.0;
    MonitorTimeMean mean;
    std::uint64_t rows = 0;
    double last_time = 0.0;
    std::vector<double> last;
    std::unique_ptr<io::CsvWriter> file;  // opened by the first row
  };
  void open(Entry& entry);

  io::OutputDir* out_;
  std::vector<Entry> entries_;
};

}  // namespace laden::run
