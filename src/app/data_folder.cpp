#include "data_folder.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace fs = std::filesystem;

namespace laden::app {

std::vector<fs::path> data_folders(const fs::path& program, const fs::path& from_program) {
  const fs::path folder = program.parent_path();
  std::vector<fs::path> tried{(folder / from_program).lexically_normal()};
  const fs::path default_layout = (folder / ".." / "share" / "laden").lexically_normal();
  if (default_layout != tried.front()) tried.push_back(default_layout);
  return tried;
}

fs::path find_data_file(const fs::path& program, const fs::path& from_program, const fs::path& relative,
                        const std::string& option) {
  std::string tried;
  for (const auto& folder : data_folders(program, from_program)) {
    const fs::path file = folder / relative;
    std::error_code error;
    if (fs::is_regular_file(file, error)) return file;
    tried += (tried.empty() ? "" : ", ") + file.string();
  }
  throw InputError(fmt::format("no {} found next to the program {}: tried {}; expected the installed data "
                               "(cmake --install) or a file named with {} FILE",
                               relative.string(), program.string(), tried, option));
}

}  // namespace laden::app
