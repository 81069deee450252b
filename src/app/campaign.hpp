// A campaign: a list of case runs (case file plus overrides) executed as
// separate `laden run` processes, in parallel where the cores allow, each
// reused when a previous run with the same resolved parameters completed.
// `laden paper` runs the campaign of the paper's cases and then its report.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "schema.hpp"

namespace laden::app {

struct CampaignRun {
  std::string name;                    // output folder name under <report>/runs/
  std::filesystem::path case_file;     // relative to the campaign file
  std::vector<std::string> overrides;  // always applied
  std::vector<std::string> quick;      // applied after overrides in --quick mode
  std::vector<std::string> requires_keys;  // case keys the run needs; skipped ("not run") while one is undeclared
};

struct Campaign {
  std::vector<CampaignRun> runs;
  std::filesystem::path report_script;  // run as: python3 SCRIPT REPORT_DIR [--quick]
};

struct CampaignOptions {
  std::filesystem::path report_dir = "report";
  bool quick = false;
  bool force = false;         // rerun even when a matching completed run exists
  int jobs = 0;               // parallel runs; 0: one per core
  std::string only;           // run only the runs whose name contains this
  std::filesystem::path laden_binary;  // this program
  std::string python = "/usr/bin/python3";
};

void declare_campaign_keys(Schema& schema);
Campaign load_campaign(const std::filesystem::path& file);

// Runs the campaign and then the report script. A run is reused when it
// completed, its case.resolved.toml matches and it is newer than the program.
// Returns an exit code: ok when
// every run that could run completed and the report was written. Each run's
// CPU and wall seconds go to <report>/runs/<name>.timing.json (kept when the
// run is reused) and all of them to <report>/runs/timings.csv.
int run_campaign(const Campaign& campaign, const CampaignOptions& options, const Schema& case_schema);

}  // namespace laden::app
