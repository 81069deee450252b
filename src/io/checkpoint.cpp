#include "checkpoint.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::io {

namespace {
constexpr std::uint64_t magic = 0x31544b504e454441ULL;  // "ADENPKT1"
}

CheckpointWriter::CheckpointWriter(std::filesystem::path file)
    : file_(std::move(file)), temporary_(file_.string() + ".tmp"), out_(temporary_, std::ios::binary) {
  if (!out_) throw std::runtime_error("cannot write checkpoint " + temporary_.string());
  value(magic);
}

void CheckpointWriter::tag(const std::string& name) { text(name); }

void CheckpointWriter::text(const std::string& s) {
  value<std::uint64_t>(s.size());
  out_.write(s.data(), static_cast<std::streamsize>(s.size()));
}

void CheckpointWriter::commit() {
  tag("end");
  out_.close();
  if (!out_) throw std::runtime_error("failed writing checkpoint " + temporary_.string());
  std::filesystem::rename(temporary_, file_);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  if (!in_) throw InputError(fmt::format("--restart {}: cannot open the checkpoint", file.string()));
  if (value<std::uint64_t>() != magic)
    throw InputError(fmt::format("--restart {}: not a laden checkpoint", file.string()));
}

void CheckpointReader::read_bytes(char* data, std::size_t n) {
  in_.read(data, static_cast<std::streamsize>(n));
  if (!in_) throw InputError(fmt::format("--restart {}: checkpoint is truncated", file_.string()));
}

std::string CheckpointReader::text() {
  const auto n = value<std::uint64_t>();
  if (n > (1u << 20)) throw InputError(fmt::format("--restart {}: checkpoint is corrupt", file_.string()));
  std::string s(n, '\0');
  read_bytes(s.data(), n);
  return s;
}

void CheckpointReader::tag(const std::string& name) {
  const std::string found = text();
  if (found != name)
    throw InputError(fmt::format("--restart {}: expected section '{}' but found '{}' (checkpoint of another "
                                 "kind of case, or of another laden version)",
                                 file_.string(), name, found));
}

}  // namespace laden::io
