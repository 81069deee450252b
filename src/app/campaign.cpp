#include "campaign.hpp"

#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "config.hpp"
#include "errors.hpp"

namespace fs = std::filesystem;

namespace laden::app {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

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

}  // namespace

void declare_campaign_keys(Schema& schema) {
  schema.string("report.script", "", "report generator, relative to the campaign file");
  schema.table_array("run", "one case run");
  schema.string("run[].name", "", "name of the run's output folder").require();
  schema.string("run[].case", "", "case file, relative to the campaign file").require();
  schema.strings("run[].set", {}, "overrides, key.path=value");
  schema.strings("run[].quick", {}, "extra overrides for --quick");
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
  };
  std::vector<Job> jobs;
  // Validate every case before running any, so a typo fails in seconds.
  for (const auto& run : campaign.runs) {
    if (!options.only.empty() && run.name.find(options.only) == std::string::npos) continue;
    Job job{&run, run.overrides, "", options.report_dir / "runs" / run.name};
    if (options.quick) job.overrides.insert(job.overrides.end(), run.quick.begin(), run.quick.end());
    job.resolved = Config::load(run.case_file, job.overrides, case_schema).resolved_toml();
    jobs.push_back(std::move(job));
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int parallel = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores, static_cast<int>(jobs.size())));
  const int threads_each = std::max(1, cores / parallel);
  std::cout << fmt::format("laden paper: {} runs{}, {} at a time with {} thread(s) each, into {}\n", jobs.size(),
                           options.quick ? " (quick tier)" : "", parallel, threads_each,
                           options.report_dir.string());

  std::mutex print;
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0}, finished{0};
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const Job& job = jobs[i];
      const bool reuse = !options.force && completed(job.out) && read_file(job.out / "case.resolved.toml") == job.resolved;
      const auto t0 = std::chrono::steady_clock::now();
      int rc = 0;
      if (!reuse) {
        fs::remove_all(job.out);
        fs::create_directories(job.out.parent_path());
        std::string command = fmt::format("{} run {} --out {} --threads {}", quoted(options.laden_binary.string()),
                                          quoted(job.run->case_file.string()), quoted(job.out.string()), threads_each);
        for (const auto& o : job.overrides) command += " --set " + quoted(o);
        const fs::path log = options.report_dir / "runs" / (job.run->name + ".console.txt");
        command += fmt::format(" > {} 2>&1", quoted(log.string()));
        rc = std::system(command.c_str());
        if (rc != 0) ++failures;
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard lock(print);
      ++finished;
      std::cout << fmt::format("[{}/{}] {:36} {}  ({:.0f} s; {:.0f} s elapsed)\n", finished.load(), jobs.size(),
                               job.run->name, reuse ? "reused" : (rc == 0 ? "done" : "FAILED, see its console.txt"),
                               seconds, total)
                << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < parallel; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  std::string command = fmt::format("{} {} {}{}", quoted(options.python), quoted(campaign.report_script.string()),
                                    quoted(options.report_dir.string()), options.quick ? " --quick" : "");
  std::cout << "writing the report: " << command << std::endl;
  const int report_rc = std::system(command.c_str());
  if (report_rc != 0) std::cout << "the report script failed\n";
  if (failures > 0) std::cout << fmt::format("{} run(s) failed\n", failures.load());
  return (failures == 0 && report_rc == 0) ? exit_code::ok : exit_code::numerical_failure;
}

}  // namespace laden::app
