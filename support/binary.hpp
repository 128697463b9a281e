#pragma once
// footlab's binary files (approximations, swept volumes, build journals): little-endian fields
// written by BinaryWriter and read back by BinaryReader, which refuses to read past the end
// (InputError naming the file and the field). A sealed file is
//   magic (8 bytes) | version (u32) | total size (u64) | payload | FNV-1a 64 of all before it,
// so that a truncated, extended or altered file is refused before its payload is read.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace footlab::support {

static_assert(std::endian::native == std::endian::little, "footlab's binary files are written little-endian");

std::uint64_t fnv1a64(std::string_view bytes);

class BinaryWriter {
 public:
  template <class T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
  }
  void put_string(std::string_view s);   // u32 length, then the bytes
  void put_bytes(std::string_view s);    // u64 length, then the bytes
  void put_doubles(const std::vector<double>& v);  // u64 count, then the values

  // A sealed file: begin_sealed writes the header, seal patches the size and appends the checksum.
  void begin_sealed(const char (&magic)[8], std::uint32_t version);
  std::string seal();

  std::string out;

 private:
  std::size_t size_at_ = 0;
};

class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  template <class T>
  T get(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string(const char* field);      // u32 length
  std::string_view get_bytes(const char* field);  // u64 length
  std::vector<double> get_doubles(const char* field);
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(std::uint64_t n, const char* field) const;
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string where_;
};

// The payload of a sealed file, after checking its magic (`kind` names the file type in the
// error), version, size and checksum; InputError naming `where` otherwise.
std::string_view open_sealed(std::string_view bytes, const char (&magic)[8], std::uint32_t version,
                             const std::string& where, const std::string& kind);

}  // namespace footlab::support
