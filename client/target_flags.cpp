#include "client/target_flags.h"

#include <algorithm>
#include <map>
#include <vector>

#include "CLI/CLI.hpp"
#include "client/criterion_names.h"

namespace luxbound::client {
namespace {

const CLI::Validator& relative_width() {
  static const CLI::Validator validator(
      [](std::string& value) -> std::string {
        double r = 0;
        if (!CLI::detail::lexical_cast(value, r) || !(r > 0 && r <= 1)) {
          return "must be a number in (0, 1], got " + value;
        }
        return "";
      },
      "in (0, 1]", "RELATIVE_WIDTH");
  return validator;
}

}  // namespace

const CLI::Validator& positive_number() {
  static const CLI::Validator validator(
      [](std::string& value) -> std::string {
        double x = 0;
        if (!CLI::detail::lexical_cast(value, x) || !(x > 0)) {
          return "must be a number > 0, got " + value;
        }
        return "";
      },
      "> 0", "POSITIVE");
  return validator;
}

void add_target_flags(CLI::App& command, TargetOptions& options) {
  command
      .add_option_function<double>(
          "--target-width-lux", [&options](const double& w) { options.target_width_lux = w; },
          "largest allowed width of each range, lx")
      ->type_name("W")
      ->check(positive_number());
  command
      .add_option_function<double>(
          "--target-relative", [&options](const double& r) { options.target_relative = r; },
          "largest allowed width / upper bound of each range, in (0, 1] (without either target "
          "the engine's default relative width applies)")
      ->type_name("R")
      ->check(relative_width());
  std::string names;
  std::vector<std::string> choices;
  for (const auto& entry : kCriterionNames) {
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
    choices.emplace_back(entry.name);
  }
  command
      .add_option_function<std::string>(
          "--criterion",
          [&options](const std::string& name) {
            options.criterion = criterion_from_name(name).value_or(v1::CRITERION_EXHAUSTIVE);
          },
          "refinement criterion: " + names +
              " (hanrahan and lischinski are baselines whose ranges are estimates, not bounds)")
      ->type_name("NAME")
      ->check(CLI::IsMember(choices))
      ->default_str("exhaustive");
  command
      .add_option_function<std::string>(
          "--scheme",
          [&options](const std::string& name) {
            options.scheme = name == "residual" ? v1::SCHEME_RESIDUAL : v1::SCHEME_CONSTANT;
          },
          "how interreflections are bounded: constant (a range per element) or residual (also "
          "a linear estimate per element with bounds on its error; both intersected)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"constant", "residual"}))
      ->default_str("constant");
  command.add_option("--max-seconds", options.max_seconds, "wall-clock budget of the solve, s")
      ->type_name("S")
      ->check(positive_number())
      ->capture_default_str();
  command
      .add_option_function<int64_t>(
          "--max-elements", [&options](const int64_t& n) { options.max_elements = n; },
          "most hierarchy elements (default: the engine's, 200000)")
      ->type_name("N")
      ->check(positive_number());
  command
      .add_option_function<int64_t>(
          "--max-links", [&options](const int64_t& n) { options.max_links = n; },
          "most links (default: the engine's, 5000000; each takes about 180 bytes)")
      ->type_name("N")
      ->check(positive_number());
  command
      .add_option_function<int64_t>(
          "--max-memory-mib", [&options](const int64_t& n) { options.max_memory_mib = n; },
          "most memory the solve may grow to, MiB (default: the engine's, 4096)")
      ->type_name("M")
      ->check(positive_number());
}

v1::Targets make_targets(const TargetOptions& options) {
  v1::Targets targets;
  if (options.target_width_lux) targets.set_max_width_lux(*options.target_width_lux);
  if (options.target_relative) targets.set_max_relative_width(*options.target_relative);
  targets.set_criterion(options.criterion);
  targets.set_scheme(options.scheme);
  targets.mutable_budget()->set_max_seconds(options.max_seconds);
  if (options.max_elements) targets.mutable_budget()->set_max_elements(*options.max_elements);
  if (options.max_links) targets.mutable_budget()->set_max_links(*options.max_links);
  if (options.max_memory_mib) {
    // Capped so the bytes fit in int64 (2^42 MiB is no limit on any machine).
    const int64_t mib = std::min(*options.max_memory_mib, int64_t{1} << 42);
    targets.mutable_budget()->set_max_memory_bytes(mib << 20);
  }
  // Outputs left empty: the engine's default, every point and grid, and every surface when the
  // scene has neither. Surfaces that reflect or emit are reported anyway, as non-targets.
  return targets;
}

std::string flag_of(std::string_view targets_field) {
  static const std::map<std::string_view, std::string_view> kFlags = {
      {"max_width_lux", "--target-width-lux"},
      {"max_relative_width", "--target-relative"},
      {"criterion", "--criterion"},
      {"scheme", "--scheme"},
      {"budget.max_seconds", "--max-seconds"},
      {"budget.max_elements", "--max-elements"},
      {"budget.max_links", "--max-links"},
      {"budget.max_memory_bytes", "--max-memory-mib"},
  };
  const auto it = kFlags.find(targets_field);
  return std::string(it == kFlags.end() ? targets_field : it->second);
}

}  // namespace luxbound::client
