#include "support/binary.hpp"

#include "support/error.hpp"

namespace footlab::support {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void BinaryWriter::put_string(std::string_view s) {
  put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
  out += s;
}

void BinaryWriter::put_bytes(std::string_view s) {
  put<std::uint64_t>(s.size());
  out += s;
}

void BinaryWriter::put_doubles(const std::vector<double>& v) {
  put<std::uint64_t>(v.size());
  for (double d : v) put(d);
}

void BinaryWriter::begin_sealed(const char (&magic)[8], std::uint32_t version) {
  out.append(magic, 8);
  put<std::uint32_t>(version);
  size_at_ = out.size();
  put<std::uint64_t>(0);  // the file's total size, patched by seal()
}

std::string BinaryWriter::seal() {
  const std::uint64_t total = out.size() + 8;
  std::memcpy(out.data() + size_at_, &total, 8);
  put<std::uint64_t>(fnv1a64(out));
  return std::move(out);
}

std::string BinaryReader::get_string(const char* field) {
  const auto n = get<std::uint32_t>(field);
  need(n, field);
  std::string s(bytes_.substr(pos_, n));
  pos_ += n;
  return s;
}

std::string_view BinaryReader::get_bytes(const char* field) {
  const auto n = get<std::uint64_t>(field);
  need(n, field);
  const std::string_view s = bytes_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> BinaryReader::get_doubles(const char* field) {
  const auto n = get<std::uint64_t>(field);
  if (n > remaining() / sizeof(double)) fail(std::string("truncated in ") + field);
  std::vector<double> v(n);
  for (auto& d : v) d = get<double>(field);
  return v;
}

void BinaryReader::fail(const std::string& what) const { throw InputError(where_, what); }

void BinaryReader::need(std::uint64_t n, const char* field) const {
  if (n > bytes_.size() - pos_) fail(std::string("truncated in ") + field);
}

std::string_view open_sealed(std::string_view bytes, const char (&magic)[8], std::uint32_t version,
                             const std::string& where, const std::string& kind) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), magic, 8) != 0)
    throw InputError(where, "not a footlab " + kind + " (bad magic number)");
  BinaryReader header(bytes.substr(8), where);
  const auto found = header.get<std::uint32_t>("version");
  if (found != version)
    throw InputError(where, "format version " + std::to_string(found) + " is not supported (this footlab reads version " +
                                std::to_string(version) + ")");
  const auto declared = header.get<std::uint64_t>("file size");
  if (bytes.size() < declared)
    throw InputError(where, "truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(declared) + " bytes");
  if (bytes.size() > declared)
    throw InputError(where, std::to_string(bytes.size() - declared) + " bytes of unexpected data after the end");
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), 8);
  if (fnv1a64(body) != stored) throw InputError(where, "checksum mismatch: the file is truncated or corrupted");
  return body.substr(8 + 4 + 8);
}

}  // namespace footlab::support
