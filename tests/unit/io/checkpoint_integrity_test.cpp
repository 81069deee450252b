// Checkpoint format 2: sections with sizes, identity, checksum; a truncated,
// corrupted or other-version file is an InputError that says which it is.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "checkpoint.hpp"
#include "errors.hpp"

namespace laden::io {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "laden_checkpoint_integrity";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / name);
  return dir / name;
}

void write_sample(const std::filesystem::path& file, const std::string& identity = "fluid.viscosity = 0.001\n") {
  CheckpointWriter w(file, identity);
  w.tag("dem");
  w.value(42.5);
  w.array(std::vector<double>(1000, 0.25));
  w.tag("fvm");
  w.value<std::uint64_t>(7);
  w.commit();
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void put_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The InputError's message, or "" when the checkpoint opened.
std::string open_error(const std::filesystem::path& file) {
  try {
    CheckpointReader r(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointIntegrity, CarriesIdentityAndReadsBack) {
  const auto file = fresh_file("good.bin");
  write_sample(file);
  CheckpointReader r(file);
  EXPECT_EQ(r.identity(), "fluid.viscosity = 0.001\n");
  Fnv1a64 h;
  const std::string id = "fluid.viscosity = 0.001\n";
  h.add(id.data(), id.size());
  EXPECT_EQ(r.identity_hash(), h.value());
  r.tag("dem");
  EXPECT_EQ(r.value<double>(), 42.5);
  EXPECT_EQ(r.array<double>(), std::vector<double>(1000, 0.25));
  r.tag("fvm");
  EXPECT_EQ(r.value<std::uint64_t>(), 7u);
  r.tag("end");
}

// A flag byte other than 0 or 1 (with a valid checksum, as the fuzz target
// makes them) is a corrupted checkpoint, not a bool loaded from garbage.
TEST(CheckpointIntegrity, FlagOtherThanZeroOrOneIsCorrupted) {
  const auto file = fresh_file("flag.bin");
  {
    CheckpointWriter w(file, "x\n");
    w.tag("run");
    w.value<std::uint8_t>(1);
    w.value<std::uint8_t>(18);
    w.commit();
  }
  CheckpointReader r(file);
  r.tag("run");
  EXPECT_TRUE(r.value<bool>());
  try {
    r.value<bool>();
    FAIL() << "a flag of 18 was read as a bool";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a flag holds 18, not 0 or 1"), std::string::npos) << e.what();
  }
}

TEST(CheckpointIntegrity, TruncatedFileIsToldApart) {
  const auto file = fresh_file("cut.bin");
  write_sample(file);
  const std::string whole = bytes_of(file);
  for (std::size_t keep : {std::size_t(4), std::size_t(20), whole.size() / 2, whole.size() - 1}) {
    put_bytes(file, whole.substr(0, keep));
    const std::string message = open_error(file);
    EXPECT_NE(message.find("truncated"), std::string::npos) << keep << " bytes: " << message;
  }
}

TEST(CheckpointIntegrity, CorruptedByteIsAChecksumMismatch) {
  const auto file = fresh_file("flip.bin");
  write_sample(file);
  std::string bytes = bytes_of(file);
  for (std::size_t at : {std::size_t(20), bytes.size() / 2, bytes.size() - 40}) {
    std::string broken = bytes;
    broken[at] = char(broken[at] ^ 0x10);
    put_bytes(file, broken);
    const std::string message = open_error(file);
    EXPECT_NE(message.find("corrupted"), std::string::npos) << "byte " << at << ": " << message;
    EXPECT_NE(message.find("checksum"), std::string::npos) << "byte " << at << ": " << message;
  }
}

TEST(CheckpointIntegrity, OtherFormatVersionIsNamed) {
  const auto file = fresh_file("version.bin");
  write_sample(file);
  std::string bytes = bytes_of(file);
  const std::uint32_t other = 3;
  std::memcpy(bytes.data() + 8, &other, sizeof other);  // the version field after the magic
  put_bytes(file, bytes);
  EXPECT_NE(open_error(file).find("format version 3"), std::string::npos) << open_error(file);
  // Format 1 had its own magic and no version field.
  put_bytes(file, std::string("ADENPKT1") + std::string(40, '\0'));
  EXPECT_NE(open_error(file).find("format version 1"), std::string::npos) << open_error(file);
  put_bytes(file, "not a checkpoint at all, just some text");
  EXPECT_NE(open_error(file).find("not a laden checkpoint"), std::string::npos);
}

TEST(CheckpointIntegrity, SectionsKeepTheirSizes) {
  const auto file = fresh_file("sections.bin");
  write_sample(file);
  {
    CheckpointReader r(file);  // leaves part of "dem" unread
    r.tag("dem");
    r.value<double>();
    try {
      r.tag("fvm");
      FAIL() << "an unread section passed";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("section 'dem' holds 8016 bytes"), std::string::npos) << e.what();
    }
  }
  {
    CheckpointReader r(file);  // reads beyond "fvm"
    r.tag("dem");
    r.value<double>();
    r.array<double>();
    r.tag("fvm");
    r.value<std::uint64_t>();
    EXPECT_THROW(r.value<double>(), InputError);
  }
  {
    CheckpointReader r(file);
    EXPECT_THROW(r.tag("sph"), InputError);
  }
}

TEST(CheckpointIntegrity, StateDigestIsFormatOneFraming) {
  // The digest hashes what format 1 wrote: its magic, each tag as a length and
  // its name, the values, and a closing "end" tag; computed here byte by byte.
  auto digest = CheckpointWriter::digest_only();
  digest.tag("dem");
  digest.value(1.5);
  digest.commit();
  std::string framed = "ADENPKT1";
  auto append = [&](const void* p, std::size_t n) { framed.append(static_cast<const char*>(p), n); };
  const std::uint64_t three = 3;
  const double value = 1.5;
  append(&three, 8);
  framed += "dem";
  append(&value, 8);
  append(&three, 8);
  framed += "end";
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : framed) hash = (hash ^ c) * 1099511628211ULL;
  EXPECT_EQ(digest.state_digest(), hash);
  // A file writer of the same state digests the same, whatever its identity.
  CheckpointWriter file_writer(fresh_file("digest.bin"), "x = 1\n");
  file_writer.tag("dem");
  file_writer.value(1.5);
  file_writer.commit();
  EXPECT_EQ(file_writer.state_digest(), hash);
}

}  // namespace
}  // namespace laden::io
