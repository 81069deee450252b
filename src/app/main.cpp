// The laden command line: run, check, help, --version.
#include <malloc.h>

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "campaign.hpp"
#include "case_commands.hpp"
#include "data_folder.hpp"
#include "errors.hpp"
#include "communicator.hpp"
#include "mpi_session.hpp"
#include "program.hpp"

namespace fs = std::filesystem;
using namespace laden;

namespace {

struct CaseOptions {
  std::string file;
  std::vector<std::string> overrides;
};

int check_case(const CaseOptions& options) {
  const run::CaseCheck check =
      run::check_case({options.file, options.overrides}, [](const std::string& line) { std::cout << line << '\n'; });
  std::cout << fmt::format("{}: valid ({} method, end time {} s)\n", options.file, check.method, check.end_time);
  return exit_code::ok;
}

int run_case(const CaseOptions& options, const std::string& out_option, int threads,
             const std::string& restart) {
  run::RunRequest request;
  request.input = {options.file, options.overrides};
  request.out = out_option;
  request.threads = threads;
  request.restart = restart;
  request.version = LADEN_VERSION;
  return run::run_case(request).exit_code;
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
  // SuperLU_dist, which Debian's hypre links, switches off glibc's mmap of
  // large blocks when it loads (mallopt); the freed arrays of a neighbour
  // rebuild then stay in the heap (+9 MB peak resident on a 27,648-particle
  // SPH run). laden keeps glibc's default.
  mallopt(M_MMAP_MAX, 65536);
  // MPI when started by mpirun (mpi_session.hpp); a plain start stays one rank.
  const parallel::MpiSession mpi(argc, argv);
  const bool speaks = parallel::Communicator::world().rank() == 0;  // one message per run, not per rank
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
  } catch (const InputError& e) {  // found the same way by every rank
    if (speaks) std::cerr << "error: " << e.what() << '\n';
    return exit_code::bad_input;
  } catch (const NumericalError& e) {
    if (speaks) std::cerr << "numerical failure: " << e.what() << '\n';
    return exit_code::numerical_failure;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    // Perhaps on this rank alone: the others would wait for it for ever.
    if (parallel::Communicator::world().distributed()) parallel::MpiSession::abort(exit_code::internal);
    return exit_code::internal;
  }
}
