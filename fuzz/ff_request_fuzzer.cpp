// Fuzz target: luxbound-ff's input handling. The input is stdin: lines are read with the
// tool's bounded line reader, each non-blank line parsed as JSON, validated (parse_request)
// and, when valid, evaluated on at most kMaxPointsEvaluated of its points (the engine's form
// factor and bounds). An exception escaping parse_request or evaluate is a crash here; the
// tool would answer it with "internal error". Checks that no answer holds NaN or infinity.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz/fuzz_check.h"
#include "nlohmann/json.hpp"
#include "server/tools/ff_evaluate.h"
#include "server/tools/ff_request.h"
#include "server/tools/line_reader.h"

namespace {

// Keeps one input's work small: a line may ask for 100000 points.
constexpr size_t kMaxPointsEvaluated = 16;
// Most lines answered per input, for the same reason.
constexpr int kMaxLines = 8;
// A small line limit, so that the fuzzer reaches the too-long path with small inputs.
constexpr size_t kLineLimit = 4096;

bool all_numbers_finite(const nlohmann::ordered_json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object()) {
    for (const auto& item : j) {
      if (!all_numbers_finite(item)) return false;
    }
  }
  return true;
}

void answer(const std::string& line) {
  const nlohmann::json input = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (input.is_discarded()) return;
  absl::StatusOr<luxbound::ff::FfRequest> request = luxbound::ff::parse_request(input);
  if (!request.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(request.status()), "a bad line is the caller's fault");
    FUZZ_CHECK(!request.status().message().empty(), "every error names what is wrong");
    return;
  }
  if (request->points.size() > kMaxPointsEvaluated) request->points.resize(kMaxPointsEvaluated);
  const absl::StatusOr<nlohmann::ordered_json> out = luxbound::ff::evaluate(*request);
  if (!out.ok()) return;
  FUZZ_CHECK(all_numbers_finite(*out), "no NaN or infinity leaves the engine");
  if (out->contains("bounds")) {
    const auto& bounds = (*out)["bounds"];
    FUZZ_CHECK(bounds["min"].get<double>() <= bounds["max"].get<double>(), "min <= max");
  }
  (void)out->dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::stringbuf in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  int lines = 0;
  for (luxbound::ff::ReadResult r;
       lines < kMaxLines && (r = luxbound::ff::read_line(in, line, kLineLimit)) !=
                                luxbound::ff::ReadResult::kEnd;
       ++lines) {
    if (r == luxbound::ff::ReadResult::kTooLong) {
      FUZZ_CHECK(line.empty(), "a line over the limit is dropped");
      continue;
    }
    FUZZ_CHECK(line.size() <= kLineLimit, "a line is at most the limit");
    if (luxbound::ff::is_blank(line)) continue;
    answer(line);
  }
  return 0;
}
