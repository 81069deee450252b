// Binary checkpoints for exact restart: raw IEEE doubles, so a resumed run is
// bit-for-bit the run that was not interrupted. Written to a temporary file and
// renamed on commit(), so the last good checkpoint survives a failed write.
//
// Format version 2 (little-endian, every count a u64, a text a u64 length and
// its bytes):
//   header   magic "LADENCKP", u32 format version, u32 0,
//            u64 identity hash (FNV-1a 64 of the identity text), identity text
//   body     the sections in order: tag(name) closes the open section and
//            starts the next, written as text(name) then the section's values
//   table    u64 section count; per section text(name), u64 offset of its
//            name in the file, u64 size of its values in bytes
//   trailer  u64 offset of the table, u64 file size, u64 checksum (FNV-1a 64
//            of every byte before it), magic "LADENEND"
// The reader checks the trailer and the checksum before anything is read, so
// a truncated file, a corrupted one and one of another format version are
// told apart; the identity (the case that wrote it) is the caller's to compare.
#pragma once
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "vec3.hpp"

namespace laden::io {

inline constexpr std::uint32_t checkpoint_format_version = 2;

// FNV-1a 64 (Fowler, Noll, Vo), the checksum and digest of the checkpoints.
class Fnv1a64 {
 public:
  static constexpr std::uint64_t offset_basis = 1469598103934665603ULL;
  void add(const char* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= static_cast<unsigned char>(data[i]);
      hash_ *= 1099511628211ULL;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = offset_basis;
};

class CheckpointWriter {
 public:
  // A checkpoint file; identity: the text that names the case (compared on restart).
  explicit CheckpointWriter(std::filesystem::path file, const std::string& identity = "");
  // Writes no file: only digests what is saved (see state_digest()).
  static CheckpointWriter digest_only();

  void tag(const std::string& name);  // closes the open section, opens the next
  template <class T> void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T> void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    put(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& s);
  void commit();  // closes with an "end" section, writes table and trailer, moves the file into place

  // FNV-1a 64 of the sections as format 1 laid them out (its magic, the
  // sections, an "end" section), so the digest of a state stays what it was
  // before the header, table and checksum existed. After commit().
  std::uint64_t state_digest() const { return state_digest_.value(); }

 private:
  struct Section {
    std::string name;
    std::uint64_t offset = 0;  // of its name
    std::uint64_t start = 0;   // of its values
    std::uint64_t size = 0;
  };
  CheckpointWriter() = default;
  void put(const char* data, std::size_t n);  // into the body (an open section)
  void raw(const char* data, std::size_t n);  // into the file and the checksum
  template <class T> void raw_value(const T& v) { raw(reinterpret_cast<const char*>(&v), sizeof(T)); }
  void raw_text(const std::string& s);
  void close_section();

  std::filesystem::path file_, temporary_;
  std::ofstream out_;
  bool to_file_ = false;
  std::uint64_t offset_ = 0;
  Fnv1a64 checksum_, state_digest_;
  std::vector<Section> sections_;
};

class CheckpointReader {
 public:
  // InputError naming what is wrong: cannot open, not a checkpoint, another
  // format version, truncated, corrupted (checksum mismatch).
  explicit CheckpointReader(const std::filesystem::path& file);
  const std::string& identity() const { return identity_; }
  std::uint64_t identity_hash() const { return identity_hash_; }

  // InputError if the next section has another name, or the open one was not
  // read to its end (a checkpoint of another kind of case or laden version).
  void tag(const std::string& name);
  template <class T> T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::is_same_v<T, bool>) {
      return flag();  // a byte other than 0 or 1 is not a bool (found by the checkpoint fuzz target)
    } else {
      T v;
      read_bytes(reinterpret_cast<char*>(&v), sizeof(T));
      return v;
    }
  }
  template <class T> std::vector<T> array() {
    static_assert(!std::is_same_v<T, bool>, "store flags as value<bool>() or as bytes");
    const auto n = value<std::uint64_t>();
    require(n, sizeof(T));
    std::vector<T> v(n);
    read_bytes(reinterpret_cast<char*>(v.data()), n * sizeof(T));
    return v;
  }
  std::string text();

 private:
  struct Section {
    std::string name;
    std::uint64_t offset = 0, size = 0;
  };
  [[noreturn]] void fail(const std::string& what) const;
  bool flag();  // one byte, 0 or 1
  void require(std::uint64_t count, std::size_t item_size);  // count items fit in the open section
  void read_bytes(char* data, std::size_t n);
  std::string raw_text(std::uint64_t limit);
  template <class T> T raw_value() {
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in_) fail("the checkpoint is truncated");
    return v;
  }

  std::filesystem::path file_;
  std::ifstream in_;
  std::string identity_;
  std::uint64_t identity_hash_ = 0;
  std::vector<Section> sections_;
  std::size_t next_ = 0;                     // index of the next section
  std::uint64_t position_ = 0, section_end_ = 0;  // in the file; no open section: equal
  std::string open_section_;
};

}  // namespace laden::io
