#include "output_dir.hpp"

#include <iostream>

namespace laden::io {


std::filesystem::path OutputDir::file(const std::string& relative) const {
  std::filesystem::create_directories(root_);
  const auto path = root_ / relative;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  return path;
}

std::filesystem::path OutputDir::shared_file(const std::string& relative) const {
  const auto path = shared_ / relative;
  std::filesystem::create_directories(path.parent_path());
  return path;
}

void OutputDir::log(const std::string& line, bool echo) {
  if (!log_.is_open()) log_.open(file("log.txt"), std::ios::app);
  log_ << line << '\n';
  log_.flush();
  if (echo && echo_) std::cout << line << std::endl;
}

}  // namespace laden::io
