// The run's output folder and its log. Nothing a run writes goes elsewhere.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace laden::io {

class OutputDir {
 public:
  // The folder is created on first use, so a case that fails validation
  // after this object exists still leaves nothing on disk.
  // echo = false: log() writes log.txt only (the scratch folders of the MPI
  // ranks after the first, so a run prints each message once).
  // shared: the run's own folder, where every rank writes its pieces of a
  // frame (vtk_pieces.hpp); by default root.
  explicit OutputDir(std::filesystem::path root, bool echo = true, std::filesystem::path shared = {})
      : root_(std::move(root)), shared_(shared.empty() ? root_ : std::move(shared)), echo_(echo) {}
  const std::filesystem::path& root() const { return root_; }
  // Absolute path of a file inside the folder; creates its parent folders.
  std::filesystem::path file(const std::string& relative) const;
  // The same in the run's own folder (for a rank above 0, not its scratch folder).
  std::filesystem::path shared_file(const std::string& relative) const;
  // Appends a line to log.txt and, when echo (and the folder echoes), to stdout.
  void log(const std::string& line, bool echo = true);

 private:
  std::filesystem::path root_, shared_;
  bool echo_ = true;
  std::ofstream log_;  // opened on first log()
};

}  // namespace laden::io
