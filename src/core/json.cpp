#include "core/json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "core/error.h"
#include "core/files.h"
#include "core/input_limits.h"

namespace di {

std::string format_tag(const std::string& kind, int version) {
  return fmt::format("domain-infer/{}@{}", kind, version);
}

void check_format(const Json& json, const std::string& kind, int version,
                  const std::string& source) {
  JsonField(json, source).check_format(kind, version);
}

namespace {

// The line and column of byte `offset` of `text` (both from 1).
SourceLocation location_at(const std::string& text, std::size_t offset, const std::string& source) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {source, line, static_cast<int>(offset - line_start) + 1};
}

// The JSON library's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 5: " prefix: the location is ours.
std::string library_message(const Json::exception& e) {
  std::string m = e.what();
  if (const std::size_t tag = m.find("] "); m.rfind("[json.exception.", 0) == 0 && tag != m.npos)
    m = m.substr(tag + 2);
  if (const std::size_t colon = m.find(": "); m.rfind("parse error", 0) == 0 && colon != m.npos)
    m = m.substr(colon + 2);
  return m;
}

// The iterator the JSON library reads the text through: it records how far the library has read,
// since the library gives no position for a duplicate key or a number out of range.
class TrackedIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackedIterator(const char* at, const char** mark) : at_(at), mark_(mark) {}
  reference operator*() const { return *at_; }
  TrackedIterator& operator++() {
    *mark_ = ++at_;
    return *this;
  }
  TrackedIterator operator++(int) {
    TrackedIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackedIterator& other) const { return at_ == other.at_; }

 private:
  const char* at_;
  const char** mark_;
};

}  // namespace

Json parse_json(const std::string& text, const std::string& source) {
  check_parse_memory(text.size(), source);
  const char* mark = text.data();
  const auto offset = [&] { return static_cast<std::size_t>(mark - text.data()); };
  // The keys seen so far in each object being read, innermost last, with where each was read.
  std::vector<std::map<std::string, std::size_t>> keys;
  const Json::parser_callback_t refuse_duplicates = [&](int, Json::parse_event_t event,
                                                        Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        keys.emplace_back();
        break;
      case Json::parse_event_t::object_end:
        keys.pop_back();
        break;
      case Json::parse_event_t::key: {
        const std::string& key = parsed.get_ref<const std::string&>();
        const auto [it, fresh] = keys.back().emplace(key, offset());
        if (!fresh) {
          const SourceLocation first = location_at(text, it->second, source);
          throw InputError(location_at(text, offset(), source),
                           fmt::format("invalid JSON: duplicate key \"{}\" in an object (first at "
                                       "line {}, column {})",
                                       key, first.line, first.column));
        }
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    return Json::parse(TrackedIterator(text.data(), &mark),
                       TrackedIterator(text.data() + text.size(), &mark), refuse_duplicates);
  } catch (const Json::parse_error& e) {
    throw InputError(location_at(text, e.byte > 0 ? e.byte - 1 : 0, source),
                     "invalid JSON: " + library_message(e));
  } catch (const Json::exception& e) {  // a number out of range: "1e999"
    throw InputError(location_at(text, offset() > 0 ? offset() - 1 : 0, source),
                     "invalid JSON: " + library_message(e));
  }
}

Json read_json_file(const std::string& path) {
  return parse_json(read_file(path), path);
}

void write_json_file(const std::string& path, const Json& json, int indent) {
  write_file_atomically(path, json.dump(indent) + "\n");
}

void write_json_file_checked(const std::string& path, const Json& json, const std::string& what,
                             const std::function<void(const Json&)>& read_back, int indent) {
  try {
    read_back(json);
  } catch (const InputError& e) {
    throw InputError("the " + what + " would not read back: " + e.what());
  }
  write_json_file(path, json, indent);
}

// ---------------------------------------------------------------------------------------------
// JsonField

namespace {

// A value as a message shows it: short, and never throwing on bad UTF-8.
std::string shown(const Json& j) {
  std::string s = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > 40)
    s = s.substr(0, 37) + "...";
  return s;
}

}  // namespace

JsonField::JsonField(const Json& value, std::string file)
    : value_(&value), file_(std::move(file)) {}

JsonField::JsonField(const Json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

JsonField JsonField::described(const Json& value, std::string where) {
  return JsonField(value, "", std::move(where));
}

std::string JsonField::where() const {
  if (file_.empty())
    return path_;
  return path_.empty() ? file_ : file_ + ": " + path_;
}

void JsonField::fail(const std::string& what) const {
  if (file_.empty())
    throw InputError(path_.empty() ? what : path_ + ": " + what);
  throw InputError(SourceLocation{file_, 0, 0}, path_, what);
}

void JsonField::check_format(const std::string& kind, int version) const {
  const std::string expected = format_tag(kind, version);
  if (!value_->is_object())
    fail("expected a JSON object of format " + expected);
  const auto it = value_->find("format");
  if (it == value_->end() || !it->is_string())
    fail("missing \"format\": \"" + expected + "\"");
  if (it->get<std::string>() != expected)
    fail("format is " + shown(*it) + ", expected \"" + expected + "\"");
}

const Json& JsonField::object() const {
  if (!value_->is_object())
    fail("expected an object");
  return *value_;
}

bool JsonField::has(const char* key) const {
  const Json& o = object();
  const auto it = o.find(key);
  return it != o.end() && !it->is_null();
}

JsonField JsonField::operator[](const char* key) const {
  const Json& o = object();
  const auto it = o.find(key);
  if (it == o.end())
    fail(fmt::format("missing field '{}'", key));
  return JsonField(*it, file_, path_.empty() ? std::string(key) : path_ + "." + key);
}

std::optional<JsonField> JsonField::optional(const char* key) const {
  if (!has(key))
    return std::nullopt;
  return (*this)[key];
}

std::vector<std::pair<std::string, JsonField>> JsonField::members() const {
  std::vector<std::pair<std::string, JsonField>> out;
  for (const auto& [key, value] : object().items()) {
    out.emplace_back(key, JsonField(value, file_, path_.empty() ? key : path_ + "." + key));
  }
  return out;
}

std::vector<JsonField> JsonField::elements(std::size_t min_size, std::size_t max_size) const {
  if (!value_->is_array())
    fail("expected an array");
  const std::size_t n = value_->size();
  if (min_size == max_size && n != min_size)
    fail(fmt::format("expected an array of {} element(s), got {}", min_size, n));
  if (n < min_size)
    fail(fmt::format("expected at least {} element(s), got {}", min_size, n));
  if (n > max_size)
    fail(fmt::format("expected at most {} element(s), got {}", max_size, n));
  std::vector<JsonField> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(JsonField((*value_)[i], file_, fmt::format("{}[{}]", path_, i)));
  return out;
}

double JsonField::number() const {
  if (!value_->is_number())
    fail("expected a number, got " + shown(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v))
    fail("not a finite number");
  return v;
}

double JsonField::number_in(double lo, double hi) const {
  const double v = number();
  if (!(v >= lo && v <= hi))
    fail(fmt::format("expected a number from {} to {}, got {}", lo, hi, v));
  return v;
}

std::string JsonField::text() const {
  if (!value_->is_string())
    fail("expected a string, got " + shown(*value_));
  return value_->get<std::string>();
}

std::string JsonField::name() const {
  std::string s = text();
  if (s.empty())
    fail("expected a non-empty string");
  return s;
}

std::string JsonField::declared_name(NameScope& scope) const {
  std::string s = text();
  scope.declare(s, file_, path_);
  return s;
}

std::string JsonField::pddl_name(const std::string& what) const {
  std::string s = text();
  check_pddl_name(s, what, file_, path_);
  return s;
}

bool JsonField::boolean() const {
  if (!value_->is_boolean())
    fail("expected true or false, got " + shown(*value_));
  return value_->get<bool>();
}

std::int64_t JsonField::integer(std::int64_t lo, std::int64_t hi) const {
  const auto out_of_range = [&] {
    fail(fmt::format("expected an integer from {} to {}, got {}", lo, hi, shown(*value_)));
  };
  if (value_->is_number_unsigned()) {
    const auto v = value_->get<std::uint64_t>();
    if (hi < 0 || v > static_cast<std::uint64_t>(hi) || static_cast<std::int64_t>(v) < lo)
      out_of_range();
    return static_cast<std::int64_t>(v);
  }
  if (value_->is_number_integer()) {
    const auto v = value_->get<std::int64_t>();
    if (v < lo || v > hi)
      out_of_range();
    return v;
  }
  if (value_->is_number())
    out_of_range();  // a fraction, an exponent form or beyond 64 bits
  fail("expected an integer, got " + shown(*value_));
}

std::uint64_t JsonField::unsigned_integer(std::uint64_t hi) const {
  const auto out_of_range = [&] {
    fail(fmt::format("expected an integer from 0 to {}, got {}", hi, shown(*value_)));
  };
  if (value_->is_number_unsigned()) {
    const auto v = value_->get<std::uint64_t>();
    if (v > hi)
      out_of_range();
    return v;
  }
  if (value_->is_number())
    out_of_range();  // negative, a fraction, an exponent form or beyond 64 bits
  fail("expected an integer, got " + shown(*value_));
}

// ---------------------------------------------------------------------------------------------
// The free-function readers: the same checks.

namespace field {

void fail(const std::string& where, const std::string& what) {
  JsonField::described(nullptr, where).fail(what);
}

const Json& member(const Json& j, const char* key, const std::string& where) {
  return JsonField::described(j, where)[key].json();
}

double number(const Json& j, const std::string& where) {
  return JsonField::described(j, where).number();
}

std::string text(const Json& j, const std::string& where) {
  return JsonField::described(j, where).text();
}

int integer(const Json& j, const std::string& where) {
  return JsonField::described(j, where).integer<int>();
}

}  // namespace field

}  // namespace di
