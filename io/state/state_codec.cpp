#include "io/state/state_codec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/output/write_failure.hpp"

namespace imrad::state_io {
namespace {

constexpr std::size_t kBufferBytes = std::size_t{1} << 20;
constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;
constexpr std::uint64_t kPrime3 = 0x165667B19E3779F9ull;
constexpr bool kLittleEndian = std::endian::native == std::endian::little;

template <typename U>
void store_le(unsigned char* out, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}

template <typename U>
U load_le(const unsigned char* in) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i)
    v = static_cast<U>(v | static_cast<U>(in[i]) << (8 * i));
  return v;
}

}  // namespace

void Checksum::round(std::uint64_t word) {
  accumulator_ += word * kPrime2;
  accumulator_ = std::rotl(accumulator_, 31);
  accumulator_ *= kPrime1;
}

void Checksum::update(const unsigned char* bytes, std::size_t count) {
  total_bytes_ += count;
  std::size_t i = 0;
  while (i < count && pending_bytes_ > 0) {
    pending_ |= static_cast<std::uint64_t>(bytes[i++]) << (8 * pending_bytes_);
    if (++pending_bytes_ == 8) {
      round(pending_);
      pending_ = 0;
      pending_bytes_ = 0;
    }
  }
  for (; i + 8 <= count; i += 8) round(load_le<std::uint64_t>(bytes + i));
  for (; i < count; ++i) pending_ |= static_cast<std::uint64_t>(bytes[i]) << (8 * pending_bytes_++);
}

std::uint64_t Checksum::value() const {
  std::uint64_t h = accumulator_ ^ total_bytes_;
  if (pending_bytes_ > 0) h = std::rotl(h ^ pending_ * kPrime1, 23) * kPrime2 + kPrime3;
  // xxHash64 avalanche.
  h ^= h >> 33;
  h *= kPrime2;
  h ^= h >> 29;
  h *= kPrime3;
  h ^= h >> 32;
  return h;
}

StateWriter::StateWriter(std::ostream* out, std::size_t buffer_bytes)
    : out_(out), buffer_(std::max<std::size_t>(buffer_bytes, 64)) {}

void StateWriter::put(const void* data, std::size_t count) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  while (count > 0) {
    if (used_ == buffer_.size()) flush();
    const std::size_t n = std::min(count, buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, bytes, n);
    used_ += n;
    bytes += n;
    count -= n;
  }
}

void StateWriter::u16(std::uint16_t v) {
  unsigned char b[2];
  store_le(b, v);
  put(b, 2);
}

void StateWriter::u32(std::uint32_t v) {
  unsigned char b[4];
  store_le(b, v);
  put(b, 4);
}

void StateWriter::u64(std::uint64_t v) {
  unsigned char b[8];
  store_le(b, v);
  put(b, 8);
}

void StateWriter::f32(float v) {
  u32(std::bit_cast<std::uint32_t>(v));
}
void StateWriter::f64(double v) {
  u64(std::bit_cast<std::uint64_t>(v));
}

void StateWriter::vec3(const Vec3& v) {
  f64(v.x());
  f64(v.y());
  f64(v.z());
}

void StateWriter::text(const std::string& s) {
  u64(s.size());
  put(s.data(), s.size());
}

void StateWriter::f64s(std::span<const double> v) {
  u64(v.size());
  if constexpr (kLittleEndian)
    put(v.data(), v.size_bytes());
  else
    for (double x : v) f64(x);
}

void StateWriter::f32s(std::span<const float> v) {
  u64(v.size());
  if constexpr (kLittleEndian)
    put(v.data(), v.size_bytes());
  else
    for (float x : v) f32(x);
}

void StateWriter::i32s(std::span<const std::int32_t> v) {
  u64(v.size());
  if constexpr (kLittleEndian)
    put(v.data(), v.size_bytes());
  else
    for (std::int32_t x : v) i32(x);
}

void StateWriter::vec3s(std::span<const Vec3> v) {
  u64(v.size());
  for (const Vec3& x : v) vec3(x);
}

void StateWriter::flush() {
  if (used_ == 0) return;
  sum_.update(buffer_.data(), used_);
  if (out_) {
    out_->write(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::streamsize>(used_));
    if (!*out_) throw write_failure("the state file");
  }
  bytes_ += used_;
  used_ = 0;
}

std::uint64_t StateWriter::checksum() {
  flush();
  return sum_.value();
}

StateReader::StateReader(std::istream& in, std::uint64_t payload_bytes, std::string file_name,
                         std::uint64_t payload_offset)
    : in_(in),
      payload_(payload_bytes),
      file_(std::move(file_name)),
      offset_(payload_offset),
      buffer_(kBufferBytes) {}

void StateReader::corrupt(const std::string& what) const {
  throw InputError(
      fmt::format("{}: corrupt state file at byte {}: {}", file_, offset_ + consumed_, what));
}

void StateReader::refill() {
  const std::uint64_t left = payload_ - fetched_;
  const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer_.size()));
  in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(n));
  if (static_cast<std::size_t>(in_.gcount()) != n)
    throw InputError(fmt::format("{}: truncated state file: it ends at byte {} of {}", file_,
                                 offset_ + fetched_ + static_cast<std::uint64_t>(in_.gcount()),
                                 offset_ + payload_));
  sum_.update(buffer_.data(), n);
  fetched_ += n;
  begin_ = 0;
  end_ = n;
}

void StateReader::get(void* data, std::size_t count) {
  if (count > remaining()) corrupt(fmt::format("{} bytes needed, {} left", count, remaining()));
  auto* bytes = static_cast<unsigned char*>(data);
  while (count > 0) {
    if (begin_ == end_) refill();
    const std::size_t n = std::min(count, end_ - begin_);
    std::memcpy(bytes, buffer_.data() + begin_, n);
    begin_ += n;
    consumed_ += n;
    bytes += n;
    count -= n;
  }
}

std::uint8_t StateReader::u8() {
  std::uint8_t v = 0;
  get(&v, 1);
  return v;
}

bool StateReader::boolean() {
  const std::uint8_t v = u8();
  if (v > 1) corrupt(fmt::format("a flag holds {}", v));
  return v == 1;
}

std::uint16_t StateReader::u16() {
  unsigned char b[2];
  get(b, 2);
  return load_le<std::uint16_t>(b);
}

std::uint32_t StateReader::u32() {
  unsigned char b[4];
  get(b, 4);
  return load_le<std::uint32_t>(b);
}

std::uint64_t StateReader::u64() {
  unsigned char b[8];
  get(b, 8);
  return load_le<std::uint64_t>(b);
}

float StateReader::f32() {
  return std::bit_cast<float>(u32());
}
double StateReader::f64() {
  return std::bit_cast<double>(u64());
}

Vec3 StateReader::vec3() {
  const double x = f64();
  const double y = f64();
  const double z = f64();
  return Vec3(x, y, z);
}

std::size_t StateReader::count(std::size_t element_bytes) {
  const std::uint64_t n = u64();
  if (element_bytes > 0 && n > remaining() / element_bytes)
    corrupt(fmt::format("a count of {} does not fit in the {} bytes left", n, remaining()));
  return static_cast<std::size_t>(n);
}

std::string StateReader::text() {
  std::string s(count(1), '\0');
  get(s.data(), s.size());
  return s;
}

std::vector<double> StateReader::f64s() {
  std::vector<double> v(count(8));
  if constexpr (kLittleEndian)
    get(v.data(), v.size() * 8);
  else
    for (double& x : v) x = f64();
  return v;
}

std::vector<float> StateReader::f32s() {
  std::vector<float> v(count(4));
  if constexpr (kLittleEndian)
    get(v.data(), v.size() * 4);
  else
    for (float& x : v) x = f32();
  return v;
}

std::vector<std::int32_t> StateReader::i32s() {
  std::vector<std::int32_t> v(count(4));
  if constexpr (kLittleEndian)
    get(v.data(), v.size() * 4);
  else
    for (std::int32_t& x : v) x = i32();
  return v;
}

std::vector<Vec3> StateReader::vec3s() {
  std::vector<Vec3> v(count(24));
  for (Vec3& x : v) x = vec3();
  return v;
}

void StateReader::expect_tag(std::uint32_t expected, const char* section) {
  if (u32() != expected) corrupt(fmt::format("the {} section is not where it should be", section));
}

void StateReader::finish(std::uint64_t expected_checksum) {
  if (remaining() != 0)
    corrupt(fmt::format("{} bytes left over after the last section", remaining()));
  if (sum_.value() != expected_checksum)
    throw InputError(
        fmt::format("{}: corrupt state file: checksum mismatch (the file was altered "
                    "or damaged after it was written)",
                    file_));
}

}  // namespace imrad::state_io
