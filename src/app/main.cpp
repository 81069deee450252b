// The laden command line: run, check, help, --version.
#include <omp.h>

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "campaign.hpp"
#include "data_folder.hpp"
#include "errors.hpp"
#include "memory_estimate.hpp"
#include "monitor_set.hpp"
#include "program.hpp"
#include "runner.hpp"
#include "simd_choice.hpp"

namespace fs = std::filesystem;
using namespace laden;

namespace {

struct CaseOptions {
  std::string file;
  std::vector<std::string> overrides;
};

std::string case_name(const Config& config, const std::string& file) {
  const auto& name = config.string("case.name");
  return name.empty() ? fs::path(file).stem().string() : name;
}

int check_case(const CaseOptions& options) {
  const Schema schema = run::full_schema();
  const Config config = Config::load(options.file, options.overrides, schema);
  const Domain domain = domain_from_config(config);
  const run::MemoryEstimate memory = run::estimate_memory(config, domain);
  std::cout << memory.text() << '\n';
  run::refuse_when_too_big(memory, config);
  const auto registry = run::full_registry();
  io::OutputDir nowhere(fs::temp_directory_path() / "laden-check-unused");  // never written
  auto simulation = registry.make(config.string("fluid.method"), config, domain, nowhere);
  run::MonitorSet monitors(config, domain, nowhere, config.string("fluid.method"));  // writes nothing
  std::cout << fmt::format("{}: valid ({} method, end time {} s)\n", options.file, config.string("fluid.method"),
                           simulation->end_time());
  return exit_code::ok;
}

int run_case(const CaseOptions& options, const std::string& out_option, int threads,
             const std::string& restart) {
  const Schema schema = run::full_schema();
  const Config config = Config::load(options.file, options.overrides, schema);
  const Domain domain = domain_from_config(config);
  const std::string name = case_name(config, options.file);
  const fs::path out_path = out_option.empty() ? fs::path("out") / name : fs::path(out_option);
  if (!restart.empty() && !fs::exists(restart))
    throw InputError(fmt::format("--restart {}: no such checkpoint file", restart));
  if (!restart.empty() && fs::exists(out_path) && fs::equivalent(fs::path(restart).parent_path(), out_path))
    throw InputError(fmt::format("--restart {}: the checkpoint lies in the output folder {}; expected a new --out "
                                 "folder for the continued run",
                                 restart, out_path.string()));
  if (threads > 0) omp_set_num_threads(threads);
  const run::MemoryEstimate memory = run::estimate_memory(config, domain);
  run::refuse_when_too_big(memory, config);  // before anything is allocated

  const auto registry = run::full_registry();
  io::OutputDir out(out_path);  // created on first write, after validation
  auto simulation = registry.make(config.string("fluid.method"), config, domain, out);
  run::MonitorSet{config, domain, out, config.string("fluid.method")};  // bad [[monitors]]: exit 2, nothing written

  run::RunOptions run_options;
  run_options.case_name = name;
  run_options.version = LADEN_VERSION;
  run_options.threads = omp_get_max_threads();
  if (!restart.empty()) {
    run_options.restart = fs::path(restart);
    // A checkpoint that is truncated, corrupted, of another format or of
    // another case is bad input: said before anything is written.
    run::open_restart_checkpoint(restart, config, name);
  }
  std::ofstream(out.file("case.resolved.toml")) << config.resolved_toml();
  const LaneWidths lanes = lane_widths_from_config(config);
  out.log(fmt::format("laden {}: case '{}' from {}, {} thread(s), case.simd = {} ({} SPH lanes, {} DEM lanes), "
                      "output in {}",
                      LADEN_VERSION, name, options.file, run_options.threads, config.string("case.simd"), lanes.sph,
                      lanes.dem, out_path.string()));
  out.log(memory.text());
  return run::run_to_end(*simulation, config, out, run_options);
}

void print_keys() {
  const Schema schema = run::full_schema();
  for (const auto& key : schema.keys()) {
    std::string def = std::holds_alternative<std::monostate>(key.default_value)
                          ? (key.required ? "required" : "optional")
                          : "default " + to_string(key.default_value);
    std::cout << fmt::format("{:32} {} ({})\n{:32}   {}\n", key.path, key.expected(), def, "", key.doc);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"laden: unresolved particle-laden flow, DEM coupled to SPH or FVM"};
  cli.set_version_flag("--version", std::string("laden ") + LADEN_VERSION);
  cli.require_subcommand(0, 1);

  CaseOptions case_options;
  std::string out_dir, restart;
  int threads = 0;
  auto* run_cmd = cli.add_subcommand("run", "run a case");
  run_cmd->add_option("case", case_options.file, "case file (TOML)")->required();
  run_cmd->add_option("--out", out_dir, "output folder (default out/<case name>)");
  run_cmd->add_option("--set", case_options.overrides, "override a key: key.path=value (repeatable)");
  run_cmd->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run_cmd->add_option("--restart", restart, "continue from a checkpoint.bin");

  CaseOptions check_options;
  auto* check_cmd = cli.add_subcommand("check", "validate a case without running it");
  check_cmd->add_option("case", check_options.file, "case file (TOML)")->required();
  check_cmd->add_option("--set", check_options.overrides, "override a key: key.path=value (repeatable)");

  app::CampaignOptions paper_options;
  std::string campaign_file;  // default: cases/campaigns/paper.toml of the data folder (data_folder.hpp)
  auto* paper_cmd = cli.add_subcommand("paper", "run every case of the paper and write report/index.html");
  paper_cmd->add_flag("--quick", paper_options.quick, "reduced resolution or duration (minutes, for CI)");
  paper_cmd->add_flag("--force", paper_options.force, "rerun cases even when a matching run exists");
  paper_cmd->add_option("--out", paper_options.report_dir, "report folder (default report)");
  paper_cmd->add_option("--jobs", paper_options.jobs, "cases run at once (default: one per core)");
  paper_cmd->add_option("--only", paper_options.only, "run only the cases whose name contains this");
  paper_cmd->add_option("--campaign", campaign_file,
                        "campaign file listing the runs (default: cases/campaigns/paper.toml in the data folder, "
                        "share/laden next to the program)");

  auto* help_cmd = cli.add_subcommand("help", "show commands, or 'help keys' for every case key");
  std::string topic;
  help_cmd->add_option("topic", topic, "keys");

  const std::string main_help = cli.help();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? exit_code::ok : exit_code::bad_input;
  }

  try {
    if (*run_cmd) return run_case(case_options, out_dir, threads, restart);
    if (*check_cmd) return check_case(check_options);
    if (*paper_cmd) {
      paper_options.laden_binary = fs::canonical("/proc/self/exe");
      if (campaign_file.empty())
        campaign_file = app::find_data_file(paper_options.laden_binary, LADEN_DATA_FROM_PROGRAM,
                                            "cases/campaigns/paper.toml", "--campaign");
      else if (!fs::is_regular_file(campaign_file))
        throw InputError(fmt::format("--campaign {}: no such campaign file", campaign_file));
      return app::run_campaign(app::load_campaign(campaign_file), paper_options, run::full_schema());
    }
    if (*help_cmd && topic == "keys") {
      print_keys();
      return exit_code::ok;
    }
    if (*help_cmd && !topic.empty()) {
      std::cerr << "laden help: unknown topic '" << topic << "': expected 'keys'\n";
      return exit_code::bad_input;
    }
    std::cout << main_help;
    return exit_code::ok;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_code::bad_input;
  } catch (const NumericalError& e) {
    std::cerr << "numerical failure: " << e.what() << '\n';
    return exit_code::numerical_failure;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return exit_code::internal;
  }
}
