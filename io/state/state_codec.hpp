#pragma once
// io-private: the primitives of the state file (docs/maintainer/dynamic.md): little-endian
// fixed-width integers, IEEE doubles and floats by their bits, strings and arrays with a u64 count,
// and a 64-bit checksum of everything written. Whatever the host's byte order.
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "solver/geometry/vec.hpp"

namespace imrad::state_io {

// A streaming 64-bit hash (the xxHash64 round and avalanche on 8-byte little-endian words;
// the tail bytes last). Not cryptographic: it catches corruption and scene edits.
class Checksum {
 public:
  void update(const unsigned char* bytes, std::size_t count);
  std::uint64_t value() const;

 private:
  void round(std::uint64_t word);
  std::uint64_t accumulator_ = 0x27D4EB2F165667C5ull;
  std::uint64_t pending_ = 0;  // bytes of an incomplete word, little-endian
  int pending_bytes_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// Writes to `out` (nullptr: hashes only, for fingerprints) through a buffer.
class StateWriter {
 public:
  explicit StateWriter(std::ostream* out, std::size_t buffer_bytes = std::size_t{1} << 20);
  ~StateWriter() = default;
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  void u8(std::uint8_t v) { put(&v, 1); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void u64(std::uint64_t v);
  void f32(float v);
  void f64(double v);
  void vec3(const Vec3& v);
  void text(const std::string& s);
  void f64s(std::span<const double> v);
  void f32s(std::span<const float> v);
  void i32s(std::span<const std::int32_t> v);
  void vec3s(std::span<const Vec3> v);

  // Writes the buffer out; the byte count and checksum cover everything put so far.
  void flush();
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t checksum();

 private:
  void put(const void* data, std::size_t count);
  std::ostream* out_;
  std::vector<unsigned char> buffer_;
  std::size_t used_ = 0;
  std::uint64_t bytes_ = 0;
  Checksum sum_;
};

// Reads `payload_bytes` from `in` (positioned at the payload); any read past them, or a count
// larger than what is left, is an InputError "FILE: corrupt state file at byte N: ...".
class StateReader {
 public:
  StateReader(std::istream& in, std::uint64_t payload_bytes, std::string file_name,
              std::uint64_t payload_offset);

  std::uint8_t u8();
  bool boolean();
  std::uint16_t u16();
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64();
  float f32();
  double f64();
  Vec3 vec3();
  std::string text();
  std::vector<double> f64s();
  std::vector<float> f32s();
  std::vector<std::int32_t> i32s();
  std::vector<Vec3> vec3s();
  // A u64 element count whose elements (at least `element_bytes` each) fit in what is left.
  std::size_t count(std::size_t element_bytes);
  // A section tag written by StateWriter::u32: a mismatch means a corrupt file.
  void expect_tag(std::uint32_t tag, const char* section);

  [[noreturn]] void corrupt(const std::string& what) const;
  const std::string& file_name() const { return file_; }
  std::uint64_t remaining() const { return payload_ - consumed_; }
  // Everything read and the checksum equal to `expected`, else corrupt.
  void finish(std::uint64_t expected_checksum);

 private:
  void get(void* data, std::size_t count);
  void refill();
  std::istream& in_;
  std::uint64_t payload_;
  std::string file_;
  std::uint64_t offset_;        // of the payload in the file, for messages
  std::uint64_t consumed_ = 0;  // payload bytes handed out
  std::uint64_t fetched_ = 0;   // payload bytes read from the stream
  std::vector<unsigned char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  Checksum sum_;
};

// Section tags: four ASCII letters as a little-endian u32.
constexpr std::uint32_t tag(const char (&name)[5]) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(name[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[3])) << 24;
}

}  // namespace imrad::state_io
