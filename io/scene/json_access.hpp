#pragma once
// io-private: strict, typed access to a parsed scene file. Every value knows its JSON pointer,
// so every complaint is one line "FILE: /json/pointer: what was expected, got what".
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/geometry/vec.hpp"

namespace imrad::scene_io {

// Insertion-ordered, so materials and layers keep the order of the file.
using Json = nlohmann::ordered_json;

// Throws InputError "FILE:LINE:COL: invalid JSON: ..." or "FILE: /path: duplicate key".
Json parse_json_text(const std::string& text, const std::string& source_name);

// An interval of accepted numbers, also the words that describe it in messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;

  static Range any() { return {}; }
  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, true};
  }
  static Range above(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, true};
  }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range half_open(double lo, double hi) { return {lo, hi, true, false}; }  // [lo, hi)
  static Range open(double lo, double hi) { return {lo, hi, false, false}; }

  bool contains(double x) const;
  std::string describe() const;  // "in [0, 1)", "> 0", ">= 0" or "" for any()
};

// "a number in [0, 1)", "an integer >= 1", ...
std::string describe_number(const Range& range, bool integer = false);

class JsonRef {
 public:
  JsonRef(const Json& value, std::string source, std::string pointer);

  const Json& json() const { return *value_; }
  const std::string& source() const { return source_; }
  const std::string& pointer() const { return pointer_; }
  // "office.json: /materials/x" (or just the file for the root), the prefix of messages.
  std::string where() const;
  // "office.json:/geometry/2", the short form used as an InputSurface origin.
  std::string origin() const { return source_ + ":" + pointer_; }

  [[noreturn]] void fail(std::string_view message) const;
  // "expected WHAT, got VALUE"
  [[noreturn]] void fail_expected(std::string_view what) const;
  std::string short_dump() const;

  // Objects.
  void expect_object() const;
  // Every key must be one of `allowed`; the first unknown one is an error naming the others.
  void check_keys(std::initializer_list<std::string_view> allowed) const;
  void check_keys(std::span<const std::string_view> allowed) const;
  bool has(std::string_view key) const;
  std::optional<JsonRef> find(std::string_view key) const;
  JsonRef at(std::string_view key) const;  // missing: "missing required key \"key\""
  std::vector<std::pair<std::string, JsonRef>> members() const;

  // Arrays.
  std::vector<JsonRef> elements() const;

  // Scalars.
  bool is_number() const { return value_->is_number(); }
  bool is_string() const { return value_->is_string(); }
  bool is_array() const { return value_->is_array(); }
  bool is_object() const { return value_->is_object(); }
  double number(const Range& range = Range::any()) const;  // finite and in range
  long long integer(const Range& range = Range::any()) const;
  // An integer in `range` that also fits an int (the message names `range` only).
  int int_value(const Range& range) const;
  bool boolean() const;
  std::string string() const;
  std::string nonempty_string() const;
  Vec3 vec3() const;       // [x, y, z], finite
  Vec3 direction() const;  // non-zero vec3, normalised
  // Exactly `count` numbers in `range`.
  std::vector<double> numbers(std::size_t count, const Range& range) const;

  // Optional members: the default when absent, else typed as above.
  double number_or(std::string_view key, double fallback, const Range& range = Range::any()) const;
  bool boolean_or(std::string_view key, bool fallback) const;

 private:
  JsonRef child(std::string pointer_suffix, const Json& value) const;

  const Json* value_;
  std::string source_;
  std::string pointer_;
};

// JSON pointer token escaping (RFC 6901): "~" → "~0", "/" → "~1".
std::string pointer_token(std::string_view key);

// Replaces line breaks so a message stays on one line.
std::string one_line(std::string text);

}  // namespace imrad::scene_io
