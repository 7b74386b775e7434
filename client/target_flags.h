// The accuracy-target and budget flags that `luxbound solve` and `luxbound submit` share, and
// the luxbound.v1.Targets they make.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "luxbound/v1/scene.pb.h"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace luxbound::client {

struct TargetOptions {
  std::optional<double> target_width_lux;  // Targets.max_width_lux
  std::optional<double> target_relative;   // Targets.max_relative_width
  luxbound::v1::Criterion criterion = luxbound::v1::CRITERION_EXHAUSTIVE;
  luxbound::v1::Scheme scheme = luxbound::v1::SCHEME_CONSTANT;
  double max_seconds = 60;                // Budget.max_seconds
  std::optional<int64_t> max_elements;    // Budget.max_elements; unset: the engine's default
  std::optional<int64_t> max_links;       // Budget.max_links; unset: the engine's default
  std::optional<int64_t> max_memory_mib;  // Budget.max_memory_bytes / 2^20; unset: default
};

// Adds --target-width-lux, --target-relative, --criterion, --scheme, --max-seconds, --max-elements,
// --max-links and --max-memory-mib to `command`; parsing fills `options`, which must outlive the
// parse. Bad values fail the parse (exit 2).
void add_target_flags(CLI::App& command, TargetOptions& options);

// A number > 0 (for flags such as --threads).
const CLI::Validator& positive_number();

// The targets of `options`, for the engine's default outputs (every point and grid; every
// surface when the scene has neither). The result still reports every surface that reflects
// or emits, marked not requested.
luxbound::v1::Targets make_targets(const TargetOptions& options);

// A field of luxbound.v1.Targets as the command line spells it ("max_width_lux" ->
// "--target-width-lux"); other fields unchanged.
std::string flag_of(std::string_view targets_field);

}  // namespace luxbound::client
