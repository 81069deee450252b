#include "monitor_set.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "dem_setup.hpp"
#include "errors.hpp"
#include "monitor_kinds.hpp"
#include "monitor_sphere_selection.hpp"

namespace laden::run {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json by_column(const std::vector<std::string>& columns, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t c = 0; c < columns.size(); ++c) j[columns[c]] = number(c < values.size() ? values[c] : not_a_number);
  return j;
}

}  // namespace

MonitorSet::MonitorSet(const Config& config, const Domain& domain, io::OutputDir& out,
                       const std::string& fluid_method)
    : out_(&out) {
  const MonitorContext context{config, domain, fluid_method, dem::case_has_spheres(config)};
  const double series = config.real("case.series_interval");
  const double default_interval = series > 0.0 ? series : config.real("case.end_time") / 500.0;
  for (const Config& table : config.tables("monitors")) {
    Entry e;
    e.name = table.string("name");
    if (!valid_name(e.name))
      table.fail("name", "a file name of letters, digits, '_', '-' and '.' (up to 64, not starting with '.')");
    for (const Entry& other : entries_)
      if (other.name == e.name) table.fail("name", "a name no other monitor has");
    e.kind = table.string("kind");
    e.monitor = make_monitor(table, context);
    e.columns = e.monitor->columns();
    e.schedule.interval = table.real("interval") > 0.0 ? table.real("interval") : default_interval;
    e.mean_from = table.real("mean_from");
    e.mean = MonitorTimeMean(e.columns.size(), e.mean_from);
    e.last.assign(e.columns.size(), not_a_number);
    e.last_time = not_a_number;
    entries_.push_back(std::move(e));
  }
}

MonitorSet::~MonitorSet() = default;
MonitorSet::MonitorSet(MonitorSet&&) noexcept = default;

std::vector<std::string> MonitorSet::names() const {
  std::vector<std::string> n;
  for (const Entry& e : entries_) n.push_back(e.name);
  return n;
}

bool MonitorSet::due(double t) const {
  for (const Entry& e : entries_)
    if (e.schedule.due(t)) return true;
  return false;
}

void MonitorSet::open(Entry& e) {
  if (e.file) return;
  std::vector<std::string> header = e.columns;
  header.insert(header.begin(), "t");
  e.file = std::make_unique<io::CsvWriter>(out_->file("monitors/" + e.name + ".csv"), header);
}

void MonitorSet::observe(double t, const FluidFields* fluid, const dem::ParticleStore* solids,
                         const dem::WallLoads* walls) {
  for (Entry& e : entries_) {
    if (!e.schedule.due(t)) continue;
    if (e.monitor->reads_walls() && !walls) throw std::logic_error("wall monitor observed without wall loads");
    std::vector<double> values = e.monitor->reads_walls() ? e.monitor->measure_walls(*walls)
                                                          : e.monitor->measure(fluid, solids);
    open(e);
    std::vector<double> row = values;
    row.insert(row.begin(), t);
    e.file->row(row);
    e.mean.add(t, values);
    e.last = std::move(values);
    e.last_time = t;
    ++e.rows;
    e.schedule.advance_past(t);
  }
}

void MonitorSet::flush() {
  for (Entry& e : entries_)
    if (e.file) e.file->flush();
}

void MonitorSet::finish(nlohmann::json& results) {
  if (entries_.empty()) return;
  nlohmann::json all = nlohmann::json::object();
  for (Entry& e : entries_) {
    open(e);  // a monitor never due still leaves its header
    e.file->flush();
    nlohmann::json j;
    j["kind"] = e.kind;
    j["interval"] = e.schedule.interval;
    j["samples"] = e.rows;
    j["t_last"] = number(e.last_time);
    j["last"] = by_column(e.columns, e.last);
    j["mean"] = by_column(e.columns, e.mean.means());
    j["mean_from"] = e.mean_from;
    j["mean_samples"] = e.mean.rows();
    j["mean_window"] = {number(e.mean.first_time()), number(e.mean.last_time())};
    e.monitor->describe(j);
    all[e.name] = std::move(j);
  }
  results["monitors"] = std::move(all);
}

void MonitorSet::save(io::CheckpointWriter& out) const {
  out.tag("monitors");
  out.value<std::uint64_t>(entries_.size());
  for (const Entry& e : entries_) {
    out.text(e.name);
    out.text(e.kind);
    out.value<std::uint64_t>(e.columns.size());
    out.value(e.schedule.next);
    out.value(e.rows);
    out.value(e.last_time);
    out.array(e.last);
    e.mean.save(out);
  }
}

void MonitorSet::load(io::CheckpointReader& in) {
  in.tag("monitors");
  const auto count = in.value<std::uint64_t>();
  for (std::uint64_t m = 0; m < count; ++m) {
    const std::string name = in.text();
    const std::string kind = in.text();
    const auto columns = in.value<std::uint64_t>();
    const auto next = in.value<std::uint64_t>();
    const auto rows = in.value<std::uint64_t>();
    const auto last_time = in.value<double>();
    auto last = in.array<double>();
    Entry* e = nullptr;
    for (Entry& candidate : entries_)
      if (candidate.name == name) e = &candidate;
    MonitorTimeMean mean(columns, e ? e->mean_from : 0.0);
    mean.load(in);
    if (!e) continue;  // no longer in the case: dropped
    if (kind != e->kind || columns != e->columns.size())
      throw InputError(fmt::format("--restart: monitor '{}' was of kind \"{}\" with {} columns in the checkpoint, "
                                   "expected kind \"{}\" with {} (rename a monitor whose geometry changed)",
                                   name, kind, columns, e->kind, e->columns.size()));
    e->schedule.next = next;
    e->rows = rows;
    e->last_time = last_time;
    e->last = std::move(last);
    e->mean = std::move(mean);
  }
}

}  // namespace laden::run
