// Where the program's data lies: the cases (with the campaigns) and the
// report tools, in <data folder>/cases and <data folder>/tools. The data
// folder is found relative to the program itself, never through a path
// compiled in: <program's folder>/<from_program>, where from_program is the
// install layout's relative path from the program's folder to the data
// (GNUInstallDirs: bin -> ../share/laden). The build tree lays out the same
// relative path, with links to the source's cases/ and tools/
// (src/CMakeLists.txt), so build/src/laden and <prefix>/bin/laden find their
// data by one rule (docs/architecture.md, "Install and the data folder").
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace laden::app {

// The data folders tried, in order, for the program at `program` (its
// resolved path, /proc/self/exe): <program's folder>/<from_program>, then the
// default layout <program's folder>/../share/laden when that differs.
std::vector<std::filesystem::path> data_folders(const std::filesystem::path& program,
                                                const std::filesystem::path& from_program);

// `relative` (e.g. cases/campaigns/paper.toml) in the first data folder that
// holds it. None does: InputError naming every path tried and `option`, the
// command-line option that names the file instead.
std::filesystem::path find_data_file(const std::filesystem::path& program, const std::filesystem::path& from_program,
                                     const std::filesystem::path& relative, const std::string& option);

}  // namespace laden::app
