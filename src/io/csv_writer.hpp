// CSV series and profiles: a header row, then rows of numbers at full precision.
#pragma once
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace laden::io {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  void row(std::span<const double> values);  // throws if the count differs from the header
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
  std::size_t columns_;
};

// Writes a whole table at once: columns[i] holds the values of header[i].
void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns);

}  // namespace laden::io
