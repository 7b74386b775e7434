// luxbound-ff: a command-line probe of the form-factor kernel and its bounds. Reads one JSON
// request per line on stdin and answers each with one JSON line on stdout (see kUsage).
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "ff_evaluate.h"
#include "ff_request.h"
#include "line_reader.h"
#include "nlohmann/json.hpp"

namespace luxbound::ff {
namespace {

constexpr std::string_view kUsage = R"(usage: luxbound-ff [--help]

Reads one JSON object per line on stdin and writes one JSON line per input line on stdout,
flushed after each line. Blank lines are skipped without output.

Input line:
  {"emitter": [[x,y,z],...], "receiver": [[x,y,z],...], "points": [[x,y,z],...],
   "normal": [nx,ny,nz], "method": "exhaustive"}
  emitter   required; a convex planar polygon, counter-clockwise seen from the side it
            emits to (3 to 32 vertices).
  receiver  optional; a convex triangle or quad whose front is its right-hand normal side.
  points    optional; receiver points at which to evaluate the form factor (at most 100000).
  normal    optional; the receiver normal at the points (normalised; nonzero). Defaults to
            the receiver's normal; required when there are points but no receiver.
  method    optional; how to bound over the receiver: exhaustive (default), linear,
            certified, simple, lischinski.
  No other keys are accepted. A line may be at most 1 MiB (1048576 bytes).

Output line:
  {"points": [{"F": f, "grad": [gx,gy,gz], "hessian": [[..],[..],[..]], "singular": b}, ...],
   "bounds": {"min": a, "max": b, "linear_error": e or null, "path": "...",
              "guaranteed": b}}
  "points" is always present, in input order: the point-to-emitter form factor with its
  3-D gradient (1/m) and Hessian (1/m^2); "singular" when the point touches the emitter
  (derivatives are then zero). "bounds" only with a receiver: F over the whole receiver
  lies in [min, max] (not guaranteed for the lischinski sampling baseline); "path" names
  what decided the bound. Numbers are printed with round-trip precision.
  A line that cannot be answered gets {"error": "<field>: <what is wrong>"} instead, and
  processing continues with the next line.

Exit status: 0 if every line was answered, 1 if any line got an error, 2 for a bad
command line or when stdout cannot be written.
)";

struct LineOutput {
  std::string json;  // one line of output, without its newline
  bool ok = false;
};

LineOutput error_line(const std::string& message) {
  const nlohmann::ordered_json j = {{"error", message}};
  return {j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace), false};
}

// nlohmann's what() without its "[json.exception.parse_error.101] " prefix.
std::string json_message(const nlohmann::json::exception& e) {
  std::string_view what = e.what();
  if (const auto end = what.find("] ");
      what.starts_with("[json.exception.") && end != std::string_view::npos) {
    what.remove_prefix(end + 2);
  }
  return std::string(what);
}

LineOutput answer(const std::string& line) {
  try {
    nlohmann::json input;
    try {
      input = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      return error_line(absl::StrCat("line: not valid JSON: ", json_message(e)));
    }
    const absl::StatusOr<FfRequest> request = parse_request(input);
    if (!request.ok()) return error_line(std::string(request.status().message()));
    const absl::StatusOr<nlohmann::ordered_json> out = evaluate(*request);
    if (!out.ok()) return error_line(std::string(out.status().message()));
    return {out->dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace), true};
  } catch (const std::exception& e) {
    return error_line(absl::StrCat("internal error: ", e.what()));
  } catch (...) {
    return error_line("internal error");
  }
}

// Answers every non-blank line of `in`; returns the exit status.
int run(std::streambuf& in, std::ostream& out) {
  bool any_failed = false;
  std::string line;
  for (ReadResult r; (r = read_line(in, line)) != ReadResult::kEnd;) {
    if (r == ReadResult::kLine && is_blank(line)) continue;
    const LineOutput o = r == ReadResult::kTooLong
                             ? error_line(absl::StrCat("line: longer than the limit of ",
                                                       kMaxLineBytes, " bytes (1 MiB)"))
                             : answer(line);
    any_failed = any_failed || !o.ok;
    out << o.json << '\n' << std::flush;
    if (!out) {
      std::cerr << "luxbound-ff: cannot write to stdout\n";
      return 2;
    }
  }
  return any_failed ? 1 : 0;
}

}  // namespace
}  // namespace luxbound::ff

int main(int argc, char** argv) {
  try {
    const std::string_view arg = argc > 1 ? argv[1] : "";
    if (argc == 2 && (arg == "--help" || arg == "-h")) {
      std::cout << luxbound::ff::kUsage;
      return 0;
    }
    if (argc > 1) {
      std::cerr << "luxbound-ff: unexpected argument '" << arg << "'; see luxbound-ff --help\n";
      return 2;
    }
    std::ios::sync_with_stdio(false);
    return luxbound::ff::run(*std::cin.rdbuf(), std::cout);
  } catch (...) {
    std::cerr << "luxbound-ff: internal error\n";
    return 2;
  }
}
