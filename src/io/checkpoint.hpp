// Binary checkpoints for exact restart: raw IEEE doubles, so a resumed run is
// bit-for-bit the run that was not interrupted. Written to a temporary file and
// renamed on commit(), so the last good checkpoint survives a failed write.
#pragma once
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "vec3.hpp"

namespace laden::io {

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::filesystem::path file);
  void tag(const std::string& name);  // section marker, checked on read
  template <class T> void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T> void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void text(const std::string& s);
  void commit();  // flush, close and move into place

 private:
  std::filesystem::path file_, temporary_;
  std::ofstream out_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& file);  // InputError if unreadable
  void tag(const std::string& name);  // InputError if the section differs
  template <class T> T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    read_bytes(reinterpret_cast<char*>(&v), sizeof(T));
    return v;
  }
  template <class T> std::vector<T> array() {
    const auto n = value<std::uint64_t>();
    std::vector<T> v(n);
    read_bytes(reinterpret_cast<char*>(v.data()), n * sizeof(T));
    return v;
  }
  std::string text();

 private:
  void read_bytes(char* data, std::size_t n);
  std::filesystem::path file_;
  std::ifstream in_;
};

}  // namespace laden::io
