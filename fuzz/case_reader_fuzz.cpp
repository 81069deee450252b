// libFuzzer target: the case reader. The input is a case file's TOML text,
// optionally followed by a line "#--set" and one --set override per line.
// Everything `laden check` does before it builds the simulation runs: the
// schema's checks, the domain, the memory estimate and the monitors; the
// simulation is built too when the estimate is below 16 MB, so the modules'
// cross-key checks run (a full-size paper case, about 48 MB, takes 7 s to
// build under the fuzzer's instrumentation: the long run's one timeout,
// kept in fuzz/regressions/case_reader/), and its SPH packing, which runs
// the fluid solver before t = 0, is at most 100 steps and 0.01 s under
// gravity (more is a run, not reading: a mutated step count or duration
// would only time out). Bad input must end in InputError (exit 2), or
// NumericalError (exit 3) for a set-up that fails numerically; any other
// exception, a crash or a sanitizer report is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "config.hpp"
#include "errors.hpp"
#include "memory_estimate.hpp"
#include "monitor_set.hpp"
#include "output_dir.hpp"
#include "program.hpp"

namespace {

struct Parsed {
  std::string toml;
  std::vector<std::string> overrides;
};

Parsed split(const std::string& input) {
  const std::string marker = "\n#--set\n";
  const auto at = input.find(marker);
  if (at == std::string::npos) return {input, {}};
  Parsed p{input.substr(0, at), {}};
  std::string rest = input.substr(at + marker.size());
  std::size_t start = 0;
  while (start < rest.size()) {
    const auto end = rest.find('\n', start);
    const std::string line = rest.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty()) p.overrides.push_back(line);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace laden;
  static const Schema schema = run::full_schema();
  static const auto registry = run::full_registry();
  const Parsed input = split(std::string(reinterpret_cast<const char*>(data), size));
  try {
    // The case file's folder is the source folder, so relative paths (solids.file) resolve.
    const Config config = Config::parse(input.toml, std::string(LADEN_SOURCE_DIR) + "/cases/fuzz.toml",
                                        input.overrides, schema);
    const Domain domain = domain_from_config(config);
    const run::MemoryEstimate memory = run::estimate_memory(config, domain);
    io::OutputDir nowhere(std::filesystem::temp_directory_path() / "laden-fuzz-unused");  // never written
    run::MonitorSet monitors(config, domain, nowhere, config.string("fluid.method"));
    const bool short_packing =
        config.integer("sph.packing.steps") <= 100 && config.real("sph.packing.gravity_duration") <= 0.01;
    if (memory.total() < 16e6 && short_packing) registry.make(config.string("fluid.method"), config, domain, nowhere);
  } catch (const InputError&) {
    return 0;  // bad input, told apart: what the program answers with exit 2
  } catch (const NumericalError&) {
    return 0;  // a set-up that fails numerically: exit 3, told apart too
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: %s\n", e.what());
    std::abort();
  }
  return 0;
}
