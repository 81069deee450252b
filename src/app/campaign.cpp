#include "campaign.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config.hpp"
#include "errors.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace laden::app {

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool completed(const fs::path& out) {
  const std::string summary = read_file(out / "summary.json");
  return summary.find("\"status\": \"completed\"") != std::string::npos;
}

// A run written before the program was last built may hold results the
// program no longer computes: it is not reused.
bool newer_than(const fs::path& file, const fs::path& program) {
  std::error_code a, b;
  const auto t_file = fs::last_write_time(file, a), t_program = fs::last_write_time(program, b);
  return !a && !b && t_file > t_program;
}

struct Timing {
  double cpu_seconds = -1.0;  // user + system of the run's process; < 0: unknown
  double wall_seconds = -1.0;
  int threads = 0;
};

Timing read_timing(const fs::path& file) {
  Timing t;
  if (!fs::exists(file)) return t;
  try {
    const auto j = nlohmann::json::parse(read_file(file));
    t.cpu_seconds = j.value("cpu_seconds", -1.0);
    t.wall_seconds = j.value("wall_seconds", -1.0);
    t.threads = j.value("threads", 0);
  } catch (const nlohmann::json::exception&) {
  }
  return t;
}

void write_timing(const fs::path& file, const Timing& t) {
  std::ofstream(file) << nlohmann::json{{"cpu_seconds", t.cpu_seconds},
                                        {"wall_seconds", t.wall_seconds},
                                        {"threads", t.threads}}
                             .dump(1)
                      << "\n";
}

// Runs `argv` with stdout and stderr into `log`; returns the exit status
// (127 when it could not start) and the child's CPU seconds.
int spawn_and_wait(const std::vector<std::string>& argv, const fs::path& log, double& cpu_seconds) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int started = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  cpu_seconds = -1.0;
  if (started != 0) return 127;
  int status = 0;
  struct rusage usage {};
  while (wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) return 127;
  }
  cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void declare_campaign_keys(Schema& schema) {
  schema.string("report.script", "", "report generator, relative to the campaign file");
  schema.table_array("run", "one case run");
  schema.string("run[].name", "", "name of the run's output folder").require();
  schema.string("run[].case", "", "case file, relative to the campaign file").require();
  schema.strings("run[].set", {}, "overrides, key.path=value");
  schema.strings("run[].quick", {}, "extra overrides for --quick");
  schema.strings("run[].requires", {},
                 "case keys this run needs (an optional variant): while one is not declared the run is skipped");
}

Campaign load_campaign(const fs::path& file) {
  Schema schema;
  declare_campaign_keys(schema);
  const Config config = Config::load(file, {}, schema);
  Campaign campaign;
  const fs::path base = file.parent_path();
  campaign.report_script = base / config.string("report.script");
  for (const auto& run : config.tables("run")) {
    CampaignRun r;
    r.name = run.string("name");
    r.case_file = base / run.string("case");
    r.overrides = run.strings("set");
    r.quick = run.strings("quick");
    r.requires_keys = run.strings("requires");
    for (const auto& other : campaign.runs)
      if (other.name == r.name) run.fail("name", "a name no other run has");
    campaign.runs.push_back(std::move(r));
  }
  return campaign;
}

int run_campaign(const Campaign& campaign, const CampaignOptions& options, const Schema& case_schema) {
  struct Job {
    const CampaignRun* run;
    std::vector<std::string> overrides;
    std::string resolved;
    fs::path out;
    Timing previous;
    std::string status;
    Timing timing;
  };
  const fs::path runs_dir = options.report_dir / "runs";
  std::vector<Job> jobs;
  std::vector<std::string> skipped;
  // Validate every case before running any, so a typo fails in seconds.
  for (const auto& run : campaign.runs) {
    if (!options.only.empty() && run.name.find(options.only) == std::string::npos) continue;
    std::string missing;
    for (const auto& key : run.requires_keys)
      if (case_schema.find(key) == nullptr) missing += (missing.empty() ? "" : ", ") + key;
    if (!missing.empty()) {
      skipped.push_back(fmt::format("{} (needs the case key(s) {}, not declared by this program)", run.name, missing));
      continue;
    }
    Job job{&run, run.overrides, "", runs_dir / run.name, {}, "", {}};
    if (options.quick) job.overrides.insert(job.overrides.end(), run.quick.begin(), run.quick.end());
    job.resolved = Config::load(run.case_file, job.overrides, case_schema).resolved_toml();
    job.previous = read_timing(runs_dir / (run.name + ".timing.json"));
    jobs.push_back(std::move(job));
  }
  // Longest first (by the last measured CPU time; unknown ones first), so the
  // last run to finish is a short one.
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
    const double ta = a.previous.cpu_seconds < 0 ? 1e30 : a.previous.cpu_seconds;
    const double tb = b.previous.cpu_seconds < 0 ? 1e30 : b.previous.cpu_seconds;
    return ta > tb;
  });
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int parallel = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores, static_cast<int>(jobs.size())));
  const int threads_each = std::max(1, cores / parallel);
  std::cout << fmt::format("laden paper: {} runs{}, {} at a time with {} thread(s) each, into {}\n", jobs.size(),
                           options.quick ? " (quick tier)" : "", parallel, threads_each,
                           options.report_dir.string());
  for (const auto& s : skipped) std::cout << "not run: " << s << "\n";
  std::cout << std::flush;
  fs::create_directories(runs_dir);

  std::mutex print;
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0}, finished{0};
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      Job& job = jobs[i];
      const fs::path timing_file = runs_dir / (job.run->name + ".timing.json");
      const bool reuse = !options.force && completed(job.out) &&
                         read_file(job.out / "case.resolved.toml") == job.resolved &&
                         newer_than(job.out / "summary.json", options.laden_binary);
      const auto t0 = std::chrono::steady_clock::now();
      int rc = 0;
      if (reuse) {
        job.timing = job.previous;
        job.status = "reused";
      } else {
        fs::remove_all(job.out);
        std::vector<std::string> argv{options.laden_binary.string(), "run", job.run->case_file.string(), "--out",
                                      job.out.string(), "--threads", std::to_string(threads_each)};
        for (const auto& o : job.overrides) argv.insert(argv.end(), {"--set", o});
        double cpu = 0.0;
        rc = spawn_and_wait(argv, runs_dir / (job.run->name + ".console.txt"), cpu);
        job.timing = {cpu, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), threads_each};
        job.status = rc == 0 ? "done" : fmt::format("FAILED (exit {}), see runs/{}.console.txt", rc, job.run->name);
        if (rc == 0) write_timing(timing_file, job.timing);
        if (rc != 0) ++failures;
      }
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard lock(print);
      ++finished;
      std::cout << fmt::format("[{}/{}] {:34} {}  (cpu {:.0f} s, wall {:.0f} s; {:.0f} s elapsed)\n", finished.load(),
                               jobs.size(), job.run->name, job.status, job.timing.cpu_seconds,
                               job.timing.wall_seconds, total)
                << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < parallel; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  // Per-run CPU seconds and what they imply for the wall time on these cores.
  double cpu_sum = 0.0, longest = 0.0;
  {
    std::ofstream csv(runs_dir / "timings.csv");
    csv << "name,status,cpu_seconds,wall_seconds,threads\n";
    for (const auto& job : jobs) {
      csv << fmt::format("{},{},{:.1f},{:.1f},{}\n", job.run->name, job.status.substr(0, job.status.find(' ')),
                         job.timing.cpu_seconds, job.timing.wall_seconds, job.timing.threads);
      if (job.timing.cpu_seconds > 0) cpu_sum += job.timing.cpu_seconds, longest = std::max(longest, job.timing.cpu_seconds);
    }
    for (const auto& s : skipped) csv << s.substr(0, s.find(' ')) << ",not run,,,\n";
  }
  // Greedy list scheduling on m cores ends between max(sum / m, longest) and
  // sum / m + (1 - 1/m) longest (Graham's bound), on a quiet machine.
  const double lower = std::max(cpu_sum / cores, longest);
  const double upper = cpu_sum / cores + (1.0 - 1.0 / cores) * longest;
  std::cout << fmt::format(
      "CPU time of the runs: {:.0f} s in all, longest {:.0f} s: on {} quiet cores {:.0f} to {:.0f} s of wall time\n",
      cpu_sum, longest, cores, lower, upper);

  std::string command = fmt::format("{} {} {}{}", quoted(options.python), quoted(campaign.report_script.string()),
                                    quoted(options.report_dir.string()), options.quick ? " --quick" : "");
  std::cout << "writing the report: " << command << std::endl;
  const int report_rc = std::system(command.c_str());
  if (report_rc != 0) std::cout << "the report script failed\n";
  if (failures > 0) std::cout << fmt::format("{} run(s) failed\n", failures.load());
  return (failures == 0 && report_rc == 0) ? exit_code::ok : exit_code::numerical_failure;
}

}  // namespace laden::app
