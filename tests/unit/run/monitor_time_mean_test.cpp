// MonitorTimeMean: the trapezoidal time mean of a monitor's columns, and its
// checkpoint: a mean saved with one number of columns is refused (InputError)
// when loaded for another, so a corrupt checkpoint cannot make a later row
// index past the arrays.
#include <gtest/gtest.h>

#include <filesystem>

#include "checkpoint.hpp"
#include "errors.hpp"
#include "monitor_time_mean.hpp"

namespace laden::run {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "laden_monitor_time_mean_test";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / name);
  return dir / name;
}

// Writes the mean into a checkpoint file and opens it at the mean's section.
io::CheckpointReader saved_and_reopened(const std::filesystem::path& file, const MonitorTimeMean& saved) {
  {
    io::CheckpointWriter w(file, "x\n");
    w.tag("mean");
    saved.save(w);
    w.commit();
  }
  io::CheckpointReader r(file);
  r.tag("mean");
  return r;
}

TEST(MonitorTimeMean, TrapezoidalMeanOfALinearSignal) {
  // f(t) = 2 t over t in [1, 3]: mean = (2 + 6) / 2 = 4 (worked by hand).
  MonitorTimeMean mean(1, 1.0);
  mean.add(0.5, {100.0});  // before mean_from: ignored
  for (double t : {1.0, 1.5, 2.5, 3.0}) mean.add(t, {2.0 * t});
  EXPECT_NEAR(mean.means()[0], 4.0, 1e-14);
}

TEST(MonitorTimeMean, ReadsBackWhatItSaved) {
  const auto file = fresh_file("same.bin");
  MonitorTimeMean saved(2, 0.0);
  saved.add(0.0, {1.0, 3.0});
  saved.add(2.0, {3.0, 3.0});
  io::CheckpointReader r = saved_and_reopened(file, saved);
  MonitorTimeMean loaded(2, 0.0);
  loaded.load(r);
  EXPECT_EQ(loaded.means(), saved.means());
}

TEST(MonitorTimeMean, ACheckpointOfOtherColumnsIsRefused) {
  const auto file = fresh_file("other.bin");
  MonitorTimeMean saved(3, 0.0);
  saved.add(0.0, {1.0, 2.0, 3.0});
  io::CheckpointReader r = saved_and_reopened(file, saved);
  MonitorTimeMean loaded(2, 0.0);
  EXPECT_THROW(loaded.load(r), InputError);
}

}  // namespace
}  // namespace laden::run
