#include "csv_writer.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace laden::io {

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : out_(file), columns_(columns.size()) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_)
    throw std::logic_error(fmt::format("CSV row has {} values for {} columns", values.size(), columns_));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += fmt::format("{:.10g}", values[i]);
  }
  out_ << line << '\n';
}

void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns) {
  if (header.size() != columns.size()) throw std::logic_error("write_csv: header and columns differ in count");
  CsvWriter writer(file, header);
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  std::vector<double> row(columns.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = columns[c].at(r);
    writer.row(row);
  }
}

}  // namespace laden::io
