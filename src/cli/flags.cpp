#include "cli/flags.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace di::cli {

namespace {

// "-o,--output" is named "--output" in messages.
std::string flag_name(const std::string& name) {
  return name.substr(name.rfind(',') == std::string::npos ? 0 : name.rfind(',') + 1);
}

constexpr std::string_view kNone = "none";
constexpr std::int64_t kMaxMegabytes = std::int64_t{1} << 20;  // 1 TB

[[noreturn]] void refuse(const std::string& name, const std::string& expected,
                         const std::string& raw) {
  throw InputError(fmt::format("{}: expected {}, got '{}'", name, expected, raw));
}

// Decimal digits only: no sign, no space, no exponent.
std::optional<std::uint64_t> parse_unsigned(const std::string& s) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size())
    return std::nullopt;  // beyond 2^64 - 1
  return v;
}

std::optional<std::int64_t> parse_signed(const std::string& s) {
  const bool negative = !s.empty() && s[0] == '-';
  const auto magnitude = parse_unsigned(negative ? s.substr(1) : s);
  if (!magnitude)
    return std::nullopt;
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (*magnitude > kMax + (negative ? 1 : 0))
    return std::nullopt;
  if (negative)
    return *magnitude == kMax + 1 ? std::numeric_limits<std::int64_t>::min()
                                  : -static_cast<std::int64_t>(*magnitude);
  return static_cast<std::int64_t>(*magnitude);
}

// A finite decimal number ("0.5", "-2", "1e-3"); no "inf", "nan" or hex.
std::optional<double> parse_number(const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::string shown(double v) {
  return fmt::format("{}", v);
}

// The integer in [lo, hi] that `raw` spells; else refused as "<what> from lo to hi<alternative>".
std::int64_t integer_in(const std::string& name, const std::string& raw, std::int64_t lo,
                        std::int64_t hi, const std::string& what = "an integer",
                        const std::string& alternative = "") {
  const auto v = parse_signed(raw);
  if (!v || *v < lo || *v > hi)
    refuse(name, fmt::format("{} from {} to {}{}", what, lo, hi, alternative), raw);
  return *v;
}

double seconds_in(const std::string& name, const std::string& raw,
                  const std::string& alternative = "") {
  const auto v = parse_number(raw);
  if (!v || !(*v > 0) || *v > FlagSet::kMaxSeconds) {
    refuse(name,
           fmt::format("seconds, a number > 0 and at most {}{}", FlagSet::kMaxSeconds, alternative),
           raw);
  }
  return *v;
}

}  // namespace

CLI::Option* FlagSet::add(const std::string& name, const std::string& help,
                          const std::string& shown_default,
                          std::function<void(const std::string&)> parse) {
  Entry& e = entries_.emplace_back();
  e.name = flag_name(name);
  e.parse = std::move(parse);
  e.option = cmd_.add_option(name, e.raw, help);
  if (!shown_default.empty())
    e.option->default_str(shown_default);
  return e.option;
}

CLI::Option* FlagSet::seconds(const std::string& name, double& target, const std::string& help) {
  return add(name, help, shown(target),
             [&target, name](const std::string& raw) { target = seconds_in(name, raw); })
      ->type_name("SECONDS");
}

CLI::Option* FlagSet::seconds(const std::string& name, std::optional<double>& target,
                              const std::string& help) {
  return add(name, help, target ? shown(*target) : std::string(kNone),
             [&target, name](const std::string& raw) {
               if (raw == kNone)
                 target.reset();
               else
                 target = seconds_in(name, raw, ", or 'none'");
             })
      ->type_name("SECONDS");
}

CLI::Option* FlagSet::count(const std::string& name, int& target, int lo, int hi,
                            const std::string& help) {
  return add(name, help, std::to_string(target),
             [&target, name, lo, hi](const std::string& raw) {
               target = static_cast<int>(integer_in(name, raw, lo, hi));
             })
      ->type_name("N");
}

CLI::Option* FlagSet::count(const std::string& name, std::optional<int>& target, int lo, int hi,
                            const std::string& help, const std::string& default_text) {
  return add(name, help, default_text,
             [&target, name, lo, hi](const std::string& raw) {
               target = static_cast<int>(integer_in(name, raw, lo, hi));
             })
      ->type_name("N");
}

CLI::Option* FlagSet::limit(const std::string& name, std::int64_t& target,
                            const std::string& help) {
  return add(name, help, target < 0 ? std::string(kNone) : std::to_string(target),
             [&target, name](const std::string& raw) {
               target = raw == kNone
                            ? -1
                            : integer_in(name, raw, 0, std::numeric_limits<std::int64_t>::max(),
                                         "an integer", ", or 'none'");
             })
      ->type_name("N");
}

std::size_t parse_megabytes(const std::string& name, const std::string& raw) {
  return static_cast<std::size_t>(integer_in(name, raw, 1, kMaxMegabytes, "megabytes, an integer"));
}

CLI::Option* FlagSet::megabytes(const std::string& name, std::size_t& target,
                                const std::string& help) {
  return add(name, help, std::to_string(target),
             [&target, name](const std::string& raw) { target = parse_megabytes(name, raw); })
      ->type_name("MB");
}

CLI::Option* FlagSet::seed(const std::string& name, std::uint64_t& target,
                           const std::string& help) {
  return add(name, help, std::to_string(target),
             [&target, name](const std::string& raw) {
               const auto v = parse_unsigned(raw);
               if (!v) {
                 refuse(name,
                        fmt::format("an integer from 0 to {}",
                                    std::numeric_limits<std::uint64_t>::max()),
                        raw);
               }
               target = *v;
             })
      ->type_name("SEED");
}

CLI::Option* FlagSet::number(const std::string& name, double& target, double lo, double hi,
                             const std::string& help) {
  return add(name, help, shown(target),
             [&target, name, lo, hi](const std::string& raw) {
               const auto v = parse_number(raw);
               if (!v || *v < lo || *v > hi)
                 refuse(name, fmt::format("a number from {} to {}", lo, hi), raw);
               target = *v;
             })
      ->type_name("X");
}

CLI::Option* FlagSet::choice(const std::string& name, std::string& target,
                             const std::vector<std::string>& choices, const std::string& help) {
  return add(name, help, target,
             [&target, name, choices](const std::string& raw) {
               if (std::find(choices.begin(), choices.end(), raw) == choices.end())
                 refuse(name, fmt::format("one of {}", fmt::join(choices, ", ")), raw);
               target = raw;
             })
      ->type_name(fmt::format("{{{}}}", fmt::join(choices, ",")));
}

namespace {

// Never destroyed: FlagSets held by a static command tree outlive any function-local static, and
// each removes itself from the registry when it goes.
std::vector<const FlagSet*>& registry() {
  static auto* sets = new std::vector<const FlagSet*>();
  return *sets;
}

}  // namespace

FlagSet::FlagSet(CLI::App& cmd) : cmd_(cmd) {
  registry().push_back(this);
}

FlagSet::~FlagSet() {
  auto& sets = registry();
  sets.erase(std::remove(sets.begin(), sets.end(), this), sets.end());
}

const std::vector<const FlagSet*>& FlagSet::all() {
  return registry();
}

CLI::Option* FlagSet::add_path(const std::string& name, PathRole role, std::string* single,
                               std::vector<std::string>* many, const std::string& help,
                               std::vector<std::string> files) {
  PathEntry e;
  e.flag = {flag_name(name), role, !name.starts_with("-")};
  e.single = single;
  e.many = many;
  e.files = std::move(files);
  paths_.push_back(std::move(e));
  CLI::Option* o =
      single ? cmd_.add_option(name, *single, help) : cmd_.add_option(name, *many, help);
  return o->type_name(role == PathRole::kInput ? "FILE" : "PATH");
}

CLI::Option* FlagSet::input(const std::string& name, std::string& target, const std::string& help) {
  return add_path(name, PathRole::kInput, &target, nullptr, help);
}

CLI::Option* FlagSet::inputs(const std::string& name, std::vector<std::string>& target,
                             const std::string& help) {
  return add_path(name, PathRole::kInput, nullptr, &target, help);
}

CLI::Option* FlagSet::output(const std::string& name, std::string& target,
                             const std::string& help) {
  return add_path(name, PathRole::kOutput, &target, nullptr, help);
}

CLI::Option* FlagSet::output_folder(const std::string& name, std::string& target,
                                    const std::string& help, std::vector<std::string> files) {
  return add_path(name, PathRole::kOutputFolder, &target, nullptr, help, std::move(files))
      ->type_name("DIR");
}

CLI::Option* FlagSet::output_files_in(const std::string& name, std::string& target,
                                      const std::string& help, std::vector<std::string> files) {
  return add_path(name, PathRole::kOutputFilesIn, &target, nullptr, help, std::move(files))
      ->type_name("DIR");
}

CLI::Option* FlagSet::json(bool& target) {
  json_ = &target;
  return cmd_.add_flag("--json", target, "Print one JSON object on standard output");
}

IoPlan FlagSet::io_plan() const {
  IoPlan plan;
  for (const PathEntry& e : paths_) {
    std::vector<std::string> values;
    if (e.single)
      values.push_back(*e.single);
    else
      values = *e.many;
    for (const std::string& v : values) {
      switch (e.flag.role) {
        case PathRole::kInput:
          plan.input(e.flag.name, v);
          break;
        case PathRole::kOutput:
          plan.output(e.flag.name, v);
          break;
        case PathRole::kOutputFolder:
          plan.output_folder(e.flag.name, v, e.files);
          break;
        case PathRole::kOutputFilesIn:
          plan.output_files_in(e.flag.name, v, e.files);
          break;
      }
    }
  }
  if (json_ && *json_)
    plan.take_standard_output("--json");
  return plan;
}

std::vector<FlagSet::PathFlag> FlagSet::path_flags() const {
  std::vector<PathFlag> out;
  for (const PathEntry& e : paths_)
    out.push_back(e.flag);
  return out;
}

bool FlagSet::given(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name)
      return e.option->count() > 0;
  return cmd_.count(name) > 0;
}

void FlagSet::check() const {
  for (const Entry& e : entries_)
    if (e.option->count() > 0)
      e.parse(e.raw);
  io_plan().check();
}

}  // namespace di::cli
