#include "checkpoint.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::io {

namespace {
constexpr std::uint64_t magic = 0x504b434e4544414cULL;      // "LADENCKP"
constexpr std::uint64_t end_magic = 0x444e454e4544414cULL;  // "LADENEND"
constexpr std::uint64_t format1_magic = 0x31544b504e454441ULL;  // "ADENPKT1", format 1 (no version field)
constexpr std::uint64_t header_size = 8 + 4 + 4 + 8 + 8;    // up to the identity text's bytes
constexpr std::uint64_t trailer_size = 4 * 8;
}  // namespace

// --- writer -----------------------------------------------------------------

CheckpointWriter::CheckpointWriter(std::filesystem::path file, const std::string& identity)
    : file_(std::move(file)), temporary_(file_.string() + ".tmp"), out_(temporary_, std::ios::binary),
      to_file_(true) {
  if (!out_) throw std::runtime_error("cannot write checkpoint " + temporary_.string());
  state_digest_.add(reinterpret_cast<const char*>(&format1_magic), sizeof format1_magic);
  raw_value(magic);
  raw_value<std::uint32_t>(checkpoint_format_version);
  raw_value<std::uint32_t>(0);
  Fnv1a64 identity_hash;
  identity_hash.add(identity.data(), identity.size());
  raw_value(identity_hash.value());
  raw_text(identity);
}

CheckpointWriter CheckpointWriter::digest_only() {
  CheckpointWriter writer;
  writer.state_digest_.add(reinterpret_cast<const char*>(&format1_magic), sizeof format1_magic);
  return writer;
}

void CheckpointWriter::raw(const char* data, std::size_t n) {
  if (to_file_) {
    out_.write(data, static_cast<std::streamsize>(n));
    checksum_.add(data, n);
  }
  offset_ += n;
}

void CheckpointWriter::raw_text(const std::string& s) {
  raw_value<std::uint64_t>(s.size());
  raw(s.data(), s.size());
}

void CheckpointWriter::put(const char* data, std::size_t n) {
  if (sections_.empty()) throw std::logic_error("CheckpointWriter: a value written before the first tag()");
  raw(data, n);
  state_digest_.add(data, n);
}

void CheckpointWriter::close_section() {
  if (!sections_.empty()) sections_.back().size = offset_ - sections_.back().start;
}

void CheckpointWriter::tag(const std::string& name) {
  close_section();
  sections_.push_back(Section{name, offset_, 0, 0});
  text(name);
  sections_.back().start = offset_;
}

void CheckpointWriter::text(const std::string& s) {
  value<std::uint64_t>(s.size());
  put(s.data(), s.size());
}

void CheckpointWriter::commit() {
  tag("end");
  close_section();
  if (!to_file_) return;
  const std::uint64_t table_offset = offset_;
  raw_value<std::uint64_t>(sections_.size());
  for (const Section& s : sections_) {
    raw_text(s.name);
    raw_value(s.offset);
    raw_value(s.size);
  }
  raw_value(table_offset);
  raw_value<std::uint64_t>(offset_ + trailer_size - sizeof(std::uint64_t));  // the file's size
  const std::uint64_t sum = checksum_.value();
  raw_value(sum);
  raw_value(end_magic);
  out_.close();
  if (!out_) throw std::runtime_error("failed writing checkpoint " + temporary_.string());
  std::filesystem::rename(temporary_, file_);
}

// --- reader -----------------------------------------------------------------

void CheckpointReader::fail(const std::string& what) const {
  throw InputError(fmt::format("--restart {}: {}", file_.string(), what));
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  if (!in_) fail("cannot open the checkpoint");
  std::error_code error;
  const std::uint64_t size = std::filesystem::file_size(file, error);
  if (error) fail("cannot open the checkpoint: " + error.message());
  const auto truncated = [&](const std::string& detail) {
    fail(fmt::format("the checkpoint is truncated: {} bytes, {} (its write was cut short, or the copy is "
                     "incomplete)",
                     size, detail));
  };
  if (size < sizeof magic) truncated("shorter than the header");
  const auto found_magic = raw_value<std::uint64_t>();
  if (found_magic == format1_magic)
    fail(fmt::format("the checkpoint has format version 1; this laden reads format version {} only (rerun the "
                     "case, or restart with the laden that wrote it)",
                     checkpoint_format_version));
  if (found_magic != magic) fail("not a laden checkpoint");
  if (size < 16) truncated("shorter than the header");
  const auto version = raw_value<std::uint32_t>();
  raw_value<std::uint32_t>();
  if (version != checkpoint_format_version)
    fail(fmt::format("the checkpoint has format version {}; this laden reads format version {} only (rerun the "
                     "case, or restart with the laden that wrote it)",
                     version, checkpoint_format_version));
  if (size < header_size + trailer_size) truncated("shorter than a header and a trailer");

  in_.seekg(static_cast<std::streamoff>(size - trailer_size));
  const auto table_offset = raw_value<std::uint64_t>();
  const auto recorded_size = raw_value<std::uint64_t>();
  const auto stored_sum = raw_value<std::uint64_t>();
  const auto found_end = raw_value<std::uint64_t>();
  if (found_end != end_magic) truncated("without the closing record");
  if (recorded_size != size)
    fail(fmt::format("the checkpoint is corrupted: it holds {} bytes, its trailer records {}", size, recorded_size));

  // Checksum of every byte before the stored one.
  in_.seekg(0);
  Fnv1a64 sum;
  std::vector<char> buffer(std::size_t(1) << 20);
  for (std::uint64_t left = size - 2 * sizeof(std::uint64_t); left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
    in_.read(buffer.data(), static_cast<std::streamsize>(n));
    if (!in_) truncated("shorter than it was while being checked");
    sum.add(buffer.data(), n);
    left -= n;
  }
  if (sum.value() != stored_sum)
    fail(fmt::format("the checkpoint is corrupted: checksum mismatch (stored {:016x}, computed {:016x} over {} "
                     "bytes)",
                     stored_sum, sum.value(), size - 2 * sizeof(std::uint64_t)));

  // The checksum holds: the header and the table are as written.
  in_.seekg(16);
  identity_hash_ = raw_value<std::uint64_t>();
  identity_ = raw_text(size);
  const std::uint64_t body = header_size + identity_.size();
  if (table_offset < body || table_offset > size - trailer_size) fail("the checkpoint is corrupted: bad table offset");
  in_.seekg(static_cast<std::streamoff>(table_offset));
  const auto count = raw_value<std::uint64_t>();
  if (count > size) fail("the checkpoint is corrupted: bad section count");
  for (std::uint64_t i = 0; i < count; ++i) {
    Section s;
    s.name = raw_text(size);
    s.offset = raw_value<std::uint64_t>();
    s.size = raw_value<std::uint64_t>();
    sections_.push_back(std::move(s));
  }
  in_.seekg(static_cast<std::streamoff>(body));
  position_ = section_end_ = body;
}

std::string CheckpointReader::raw_text(std::uint64_t limit) {
  const auto n = raw_value<std::uint64_t>();
  if (n > limit) fail("the checkpoint is corrupted: a text longer than the file");
  std::string s(n, '\0');
  in_.read(s.data(), static_cast<std::streamsize>(n));
  if (!in_) fail("the checkpoint is truncated");
  return s;
}

void CheckpointReader::require(std::uint64_t count, std::size_t item_size) {
  if (count > (section_end_ - position_) / item_size)
    fail(fmt::format("reading past the end of checkpoint section '{}' ({} bytes left, {} x {} asked): a checkpoint "
                     "of another kind of case, or of another laden version",
                     open_section_, section_end_ - position_, count, item_size));
}

void CheckpointReader::read_bytes(char* data, std::size_t n) {
  require(n, 1);
  in_.read(data, static_cast<std::streamsize>(n));
  if (!in_) fail("the checkpoint is truncated");
  position_ += n;
}

bool CheckpointReader::flag() {
  static_assert(sizeof(bool) == 1, "flags are written as one byte");
  unsigned char byte = 0;
  read_bytes(reinterpret_cast<char*>(&byte), 1);
  if (byte > 1) fail(fmt::format("a flag holds {}, not 0 or 1: the checkpoint is corrupted", byte));
  return byte == 1;
}

std::string CheckpointReader::text() {
  const auto n = value<std::uint64_t>();
  require(n, 1);
  std::string s(n, '\0');
  read_bytes(s.data(), n);
  return s;
}

void CheckpointReader::tag(const std::string& name) {
  if (position_ != section_end_) {
    const std::uint64_t size = sections_[next_ - 1].size;
    fail(fmt::format("checkpoint section '{}' holds {} bytes, the case read {} of them: a checkpoint of another "
                     "kind of case, or of another laden version",
                     open_section_, size, size - (section_end_ - position_)));
  }
  if (next_ >= sections_.size())
    fail(fmt::format("expected checkpoint section '{}' after the last one, '{}'", name, open_section_));
  const Section& s = sections_[next_];
  if (s.name != name)
    fail(fmt::format("expected checkpoint section '{}' but found '{}' (a checkpoint of another kind of case, or of "
                     "another laden version)",
                     name, s.name));
  if (s.offset != position_) fail("the checkpoint is corrupted: its section table does not match its sections");
  const std::string inline_name = raw_text(s.size + name.size());
  if (inline_name != name) fail("the checkpoint is corrupted: its section table does not match its sections");
  position_ = s.offset + sizeof(std::uint64_t) + name.size();
  section_end_ = position_ + s.size;
  open_section_ = name;
  ++next_;
}

}  // namespace laden::io
