#include "io/scene/json_access.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "io/input_error.hpp"

namespace imrad::scene_io {
namespace {

// 1-based line and column of the byte nlohmann reports (the last one it read, 1-based).
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t byte) {
  const std::size_t last = std::min(byte == 0 ? 0 : byte - 1, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < last; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, last - line_start + 1};
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1, column 5: WHY";
// the position is printed our way, so keep WHY only.
std::string parse_error_reason(const std::string& what) {
  const std::size_t at = what.find("parse error");
  const std::size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// Tracks where the parser is, to name a duplicate key by its JSON pointer (nlohmann silently
// keeps the last value, which would hide a typo'd copy-paste).
class DuplicateKeyWatch {
 public:
  bool on_event(Json::parse_event_t event, const Json& parsed) {
    using Event = Json::parse_event_t;
    switch (event) {
      case Event::object_start:
        frames_.push_back({false, 0, {}, {}});
        break;
      case Event::array_start:
        frames_.push_back({true, 0, {}, {}});
        break;
      case Event::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second && !duplicate_) duplicate_ = pointer();
        break;
      }
      case Event::value:
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
        break;
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
        break;
    }
    return true;
  }
  const std::optional<std::string>& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  std::string pointer() const {
    std::string out;
    for (const Frame& frame : frames_) {
      out += '/';
      out += frame.is_array ? std::to_string(frame.index) : pointer_token(frame.key);
    }
    return out;
  }
  std::vector<Frame> frames_;
  std::optional<std::string> duplicate_;
};

std::string format_bound(double x) {
  return fmt::format("{}", x);
}

}  // namespace

Json parse_json_text(const std::string& text, const std::string& source_name) {
  DuplicateKeyWatch watch;
  Json root;
  try {
    root = Json::parse(
        text,
        [&watch](int /*depth*/, Json::parse_event_t event, Json& parsed) {
          return watch.on_event(event, parsed);
        },
        /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& error) {
    const auto [line, column] = line_and_column(text, error.byte);
    throw InputError(one_line(fmt::format("{}:{}:{}: invalid JSON: {}", source_name, line, column,
                                          parse_error_reason(error.what()))));
  } catch (const nlohmann::json::exception& error) {
    // Number overflow (out_of_range.406) carries no position: find the quoted token instead.
    const std::string what = error.what();
    const std::size_t bracket = what.find("] ");
    const std::string reason = bracket == std::string::npos ? what : what.substr(bracket + 2);
    const std::size_t open = reason.find('\'');
    const std::size_t close = open == std::string::npos ? open : reason.find('\'', open + 1);
    const std::size_t at = close == std::string::npos
                               ? std::string::npos
                               : text.find(reason.substr(open + 1, close - open - 1));
    if (at != std::string::npos) {
      const auto [line, column] = line_and_column(text, at + 1);
      throw InputError(
          one_line(fmt::format("{}:{}:{}: invalid JSON: {}", source_name, line, column, reason)));
    }
    throw InputError(one_line(fmt::format("{}: invalid JSON: {}", source_name, reason)));
  }
  if (watch.duplicate())
    throw InputError(
        one_line(fmt::format("{}: {}: duplicate key", source_name, *watch.duplicate())));
  return root;
}

bool Range::contains(double x) const {
  const bool above_lo = lo_inclusive ? x >= lo : x > lo;
  const bool below_hi = hi_inclusive ? x <= hi : x < hi;
  return above_lo && below_hi;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("in {}{}, {}{}", lo_inclusive ? "[" : "(", format_bound(lo),
                       format_bound(hi), hi_inclusive ? "]" : ")");
  if (has_lo) return fmt::format("{} {}", lo_inclusive ? ">=" : ">", format_bound(lo));
  if (has_hi) return fmt::format("{} {}", hi_inclusive ? "<=" : "<", format_bound(hi));
  return {};
}

std::string describe_number(const Range& range, bool integer) {
  const std::string bounds = range.describe();
  const std::string noun = integer ? "an integer" : "a number";
  return bounds.empty() ? noun : noun + " " + bounds;
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

JsonRef::JsonRef(const Json& value, std::string source, std::string pointer)
    : value_(&value), source_(std::move(source)), pointer_(std::move(pointer)) {}

std::string JsonRef::where() const {
  return pointer_.empty() ? source_ : source_ + ": " + pointer_;
}

void JsonRef::fail(std::string_view message) const {
  throw InputError(one_line(fmt::format("{}: {}", where(), message)));
}

void JsonRef::fail_expected(std::string_view what) const {
  fail(fmt::format("expected {}, got {}", what, short_dump()));
}

std::string JsonRef::short_dump() const {
  constexpr std::size_t kMaxChars = 60;
  std::string text = value_->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
  return text;
}

JsonRef JsonRef::child(std::string pointer_suffix, const Json& value) const {
  std::string pointer = pointer_;
  pointer += '/';
  pointer += pointer_suffix;
  return JsonRef(value, source_, std::move(pointer));
}

void JsonRef::expect_object() const {
  if (!value_->is_object()) fail_expected("an object");
}

void JsonRef::check_keys(std::initializer_list<std::string_view> allowed) const {
  check_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void JsonRef::check_keys(std::span<const std::string_view> allowed) const {
  expect_object();
  for (const auto& [key, value] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view name : allowed) {
      if (!list.empty()) list += ", ";
      list += name;
    }
    child(pointer_token(key), value).fail(fmt::format("unknown key (expected one of: {})", list));
  }
}

bool JsonRef::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

std::optional<JsonRef> JsonRef::find(std::string_view key) const {
  expect_object();
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return child(pointer_token(key), *it);
}

JsonRef JsonRef::at(std::string_view key) const {
  std::optional<JsonRef> found = find(key);
  if (!found) fail(fmt::format("missing required key \"{}\"", key));
  return *found;
}

std::vector<std::pair<std::string, JsonRef>> JsonRef::members() const {
  expect_object();
  std::vector<std::pair<std::string, JsonRef>> out;
  for (const auto& [key, value] : value_->items())
    out.emplace_back(key, child(pointer_token(key), value));
  return out;
}

std::vector<JsonRef> JsonRef::elements() const {
  if (!value_->is_array()) fail_expected("an array");
  std::vector<JsonRef> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.push_back(child(std::to_string(i), (*value_)[i]));
  return out;
}

double JsonRef::number(const Range& range) const {
  if (!value_->is_number()) fail_expected(describe_number(range));
  const double x = value_->get<double>();
  if (!std::isfinite(x) || !range.contains(x)) fail_expected(describe_number(range));
  return x;
}

long long JsonRef::integer(const Range& range) const {
  const std::string what = describe_number(range, true);
  // Integers beyond ±9e15 are not exact in a double and never needed: rejected.
  constexpr double kLargest = 9.0e15;
  if (value_->is_number_integer()) {
    const double x = value_->get<double>();
    if (std::abs(x) > kLargest || !range.contains(x)) fail_expected(what);
    return value_->get<long long>();
  }
  // 31.0 is an integer written as a float.
  if (value_->is_number_float()) {
    const double x = value_->get<double>();
    if (std::isfinite(x) && std::floor(x) == x && std::abs(x) <= kLargest && range.contains(x))
      return static_cast<long long>(x);
  }
  fail_expected(what);
}

int JsonRef::int_value(const Range& range) const {
  const long long value = integer(range);
  if (value > std::numeric_limits<int>::max() || value < std::numeric_limits<int>::min())
    fail_expected(fmt::format("{} (at most {})", describe_number(range, true),
                              std::numeric_limits<int>::max()));
  return static_cast<int>(value);
}

bool JsonRef::boolean() const {
  if (!value_->is_boolean()) fail_expected("true or false");
  return value_->get<bool>();
}

std::string JsonRef::string() const {
  if (!value_->is_string()) fail_expected("a string");
  return value_->get<std::string>();
}

std::string JsonRef::nonempty_string() const {
  if (!value_->is_string() || value_->get_ref<const std::string&>().empty())
    fail_expected("a non-empty string");
  return value_->get<std::string>();
}

Vec3 JsonRef::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail_expected("an array of 3 numbers");
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const Json& x = (*value_)[static_cast<std::size_t>(i)];
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail_expected("an array of 3 numbers");
    out[i] = x.get<double>();
  }
  return out;
}

Vec3 JsonRef::direction() const {
  const Vec3 v = vec3();
  const double length = v.norm();
  if (!(length > 0.0) || !std::isfinite(length)) fail_expected("a non-zero direction [x, y, z]");
  return v / length;
}

std::vector<double> JsonRef::numbers(std::size_t count, const Range& range) const {
  const std::string bounds = range.describe();
  const std::string what =
      fmt::format("an array of {} {}{}", count, count == 1 ? "number" : "numbers",
                  bounds.empty() ? std::string() : fmt::format(" {}", bounds));
  if (!value_->is_array() || value_->size() != count) fail_expected(what);
  std::vector<double> out;
  out.reserve(count);
  for (const JsonRef& element : elements()) out.push_back(element.number(range));
  return out;
}

double JsonRef::number_or(std::string_view key, double fallback, const Range& range) const {
  const std::optional<JsonRef> found = find(key);
  return found ? found->number(range) : fallback;
}

bool JsonRef::boolean_or(std::string_view key, bool fallback) const {
  const std::optional<JsonRef> found = find(key);
  return found ? found->boolean() : fallback;
}

}  // namespace imrad::scene_io
