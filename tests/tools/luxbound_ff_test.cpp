// End-to-end tests of the luxbound-ff probe: run the built binary on fixed input lines and check
// its JSON output lines and exit status.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"
#include "luxbound/polygon.h"
#include "nlohmann/json.hpp"

extern char** environ;

namespace luxbound {
namespace {

using nlohmann::json;

constexpr const char* kBinary = LUXBOUND_FF_PATH;

// The 2x2 square at height 1 above the origin, facing down (-z).
constexpr const char* kSquare = "[[-1,-1,1],[-1,1,1],[1,1,1],[1,-1,1]]";
// Its form factor from the origin facing up (MATH.md check value).
constexpr double kSquareF = 0.5541264240;
const std::string kGood =
    std::string(R"({"emitter": )") + kSquare + R"(, "points": [[0,0,0]], "normal": [0,0,1]})";
// The unit square around the origin in the floor plane, facing up.
constexpr const char* kFloor = "[[-0.5,-0.5,0],[0.5,-0.5,0],[0.5,0.5,0],[-0.5,0.5,0]]";

struct RunResult {
  std::vector<std::string> lines;  // stdout, split at '\n'
  bool ends_with_newline = true;   // stdout was empty or ended with '\n'
  int exit_code = -1;              // -1 if the process did not exit normally
};

// Runs luxbound-ff with `args` on `input` (through a file on stdin) and collects stdout.
RunResult run_ff(const std::string& input, const std::string& args = "") {
  RunResult result;
  std::string path = ::testing::TempDir() + "luxbound_ff_input_XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd < 0) {
    ADD_FAILURE() << "mkstemp failed";
    return result;
  }
  for (std::size_t done = 0; done < input.size();) {
    const ssize_t n = write(fd, input.data() + done, input.size() - done);
    if (n <= 0) {
      ADD_FAILURE() << "cannot write the input file";
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  close(fd);
  const std::string command = std::string("'") + kBinary + "' " + args + " < '" + path + "'";
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) {
    ADD_FAILURE() << "popen failed: " << command;
    std::remove(path.c_str());
    return result;
  }
  std::string out;
  char buf[65536];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  std::remove(path.c_str());
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  result.ends_with_newline = out.empty() || out.back() == '\n';
  for (std::size_t start = 0; start < out.size();) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    result.lines.push_back(out.substr(start, end - start));
    start = end + 1;
  }
  return result;
}

json parse(const std::string& line) {
  json j = json::parse(line, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "output is not JSON: " << line;
  return j;
}

// The error message of an output line, or "" (with a test failure) if it is not an error.
std::string error_of(const std::string& line) {
  const json j = parse(line);
  if (!j.is_object() || j.size() != 1 || !j.contains("error") || !j["error"].is_string()) {
    ADD_FAILURE() << "not an error line: " << line;
    return "";
  }
  return j["error"].get<std::string>();
}

void expect_good_answer(const std::string& line) {
  const json j = parse(line);
  ASSERT_TRUE(j.is_object()) << line;
  ASSERT_FALSE(j.contains("error")) << line;
  ASSERT_EQ(j["points"].size(), 1u) << line;
  EXPECT_NEAR(j["points"][0]["F"].get<double>(), kSquareF, 1e-9) << line;
}

std::set<std::string> all_path_names() {
  std::set<std::string> names;
  for (BoundPath p : {BoundPath::kNotFacing, BoundPath::kVertexMax, BoundPath::kConcavityLp,
                      BoundPath::kGeometric, BoundPath::kKernel, BoundPath::kSingularFallback,
                      BoundPath::kSampled}) {
    names.insert(std::string(to_string(p)));
  }
  return names;
}

ConvexPolygon polygon(const json& vertices) {
  std::vector<Vec3> v;
  for (const json& p : vertices) {
    v.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  }
  absl::StatusOr<ConvexPolygon> poly = make_convex_polygon(v);
  EXPECT_TRUE(poly.ok()) << poly.status();
  return poly.ok() ? *poly : ConvexPolygon{};
}

TEST(LuxboundFf, SquareFormFactorFromTheOrigin) {
  const RunResult r = run_ff(kGood + "\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_TRUE(r.ends_with_newline);
  const json j = parse(r.lines[0]);
  ASSERT_TRUE(j.is_object());
  EXPECT_FALSE(j.contains("bounds")) << "no receiver, so no bounds";
  ASSERT_EQ(j["points"].size(), 1u);
  const json& p = j["points"][0];
  EXPECT_NEAR(p["F"].get<double>(), kSquareF, 1e-9);
  EXPECT_FALSE(p["singular"].get<bool>());
  ASSERT_EQ(p["grad"].size(), 3u);
  EXPECT_NEAR(p["grad"][0].get<double>(), 0, 1e-12);  // symmetric about the z axis
  EXPECT_NEAR(p["grad"][1].get<double>(), 0, 1e-12);
  EXPECT_GT(p["grad"][2].get<double>(), 0);  // closer to the emitter, more light
  ASSERT_EQ(p["hessian"].size(), 3u);
  for (int r0 = 0; r0 < 3; ++r0) {
    ASSERT_EQ(p["hessian"][r0].size(), 3u);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(p["hessian"][r0][c].get<double>(), p["hessian"][c][r0].get<double>());
    }
  }
}

TEST(LuxboundFf, PrintsTheEngineValuesExactly) {
  // Round-trip precision: the printed numbers are the engine's doubles, bit for bit.
  const json points = {{0.3, -0.2, 0.1}, {1.0 / 3, 0.7, 0.0}, {-0.9, 0.123456789, 0.5}};
  const json line = {{"emitter", json::parse(kSquare)}, {"points", points}, {"normal", {0, 0, 1}}};
  const RunResult r = run_ff(line.dump() + "\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  const json out = parse(r.lines[0]);
  ASSERT_EQ(out["points"].size(), points.size());
  const ConvexPolygon emitter = polygon(json::parse(kSquare));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 x{points[i][0].get<double>(), points[i][1].get<double>(),
                 points[i][2].get<double>()};
    const PointFormFactor f = point_form_factor(x, {0, 0, 1}, emitter, Derivatives::kHessian);
    const json& p = out["points"][i];
    EXPECT_EQ(p["F"].get<double>(), f.F) << i;
    EXPECT_EQ(p["singular"].get<bool>(), f.singular) << i;
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(p["grad"][a].get<double>(), f.grad[a]) << i;
      for (int b = 0; b < 3; ++b) EXPECT_EQ(p["hessian"][a][b].get<double>(), f.hessian(a, b));
    }
  }
}

TEST(LuxboundFf, PointOnTheEmitterIsSingular) {
  const RunResult r = run_ff(std::string(R"({"emitter": )") + kSquare +
                             R"(, "points": [[0,0,1]], "normal": [0,0,1]})" + "\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  const json p = parse(r.lines[0])["points"][0];
  EXPECT_TRUE(p["singular"].get<bool>());
  EXPECT_EQ(p["grad"], json::parse("[0.0,0.0,0.0]"));
}

TEST(LuxboundFf, ReceiverGivesBoundsForEveryMethod) {
  const std::set<std::string> paths = all_path_names();
  const ConvexPolygon emitter = polygon(json::parse(kSquare));
  const ConvexPolygon receiver = polygon(json::parse(kFloor));
  for (const char* method : {"exhaustive", "linear", "certified", "simple", "lischinski"}) {
    SCOPED_TRACE(method);
    // No normal: the points take the receiver's (up), so F at the origin is the check value.
    const std::string line = std::string(R"({"emitter": )") + kSquare + R"(, "receiver": )" +
                             kFloor + R"(, "points": [[0,0,0],[0.5,0.5,0],[-0.25,0.1,0]],)" +
                             R"( "method": ")" + method + "\"}";
    const RunResult r = run_ff(line + "\n");
    EXPECT_EQ(r.exit_code, 0);
    ASSERT_EQ(r.lines.size(), 1u);
    const json j = parse(r.lines[0]);
    ASSERT_TRUE(j.contains("bounds")) << r.lines[0];
    EXPECT_NEAR(j["points"][0]["F"].get<double>(), kSquareF, 1e-9);
    const json& b = j["bounds"];
    const double lo = b["min"].get<double>(), hi = b["max"].get<double>();
    EXPECT_LE(lo, hi);
    EXPECT_EQ(paths.count(b["path"].get<std::string>()), 1u) << b["path"];
    ASSERT_TRUE(b["guaranteed"].is_boolean());
    EXPECT_TRUE(b["linear_error"].is_null() || b["linear_error"].is_number());
    if (b["guaranteed"].get<bool>()) {
      for (const json& p : j["points"]) {
        EXPECT_LE(lo, p["F"].get<double>());
        EXPECT_GE(hi, p["F"].get<double>());
      }
    }
    // The very numbers of the engine.
    const absl::StatusOr<FormFactorBounds> e =
        form_factor_bounds(receiver, emitter, *parse_bound_method(method));
    ASSERT_TRUE(e.ok()) << e.status();
    EXPECT_EQ(lo, e->min);
    EXPECT_EQ(hi, e->max);
    EXPECT_EQ(b["path"].get<std::string>(), to_string(e->path));
    EXPECT_EQ(b["guaranteed"].get<bool>(), e->guaranteed);
    EXPECT_EQ(b["linear_error"].is_null(), !e->linear_error.has_value());
    if (e->linear_error) {
      EXPECT_EQ(b["linear_error"].get<double>(), *e->linear_error);
    }
  }
}

TEST(LuxboundFf, ReceiverFacingAwayIsNotFacing) {
  // The floor square wound clockwise seen from above faces down, away from the emitter.
  const std::string line = std::string(R"({"emitter": )") + kSquare +
                           R"(, "receiver": [[-0.5,-0.5,0],[-0.5,0.5,0],[0.5,0.5,0],[0.5,-0.5,0]],)"
                           R"( "points": [[0,0,0]]})";
  const RunResult r = run_ff(line + "\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  const json j = parse(r.lines[0]);
  EXPECT_EQ(j["points"][0]["F"].get<double>(), 0.0);  // default normal: the receiver's (-z)
  EXPECT_EQ(j["bounds"]["path"].get<std::string>(), to_string(BoundPath::kNotFacing));
  EXPECT_LE(j["bounds"]["min"].get<double>(), 0.0);
  EXPECT_GE(j["bounds"]["max"].get<double>(), 0.0);
}

TEST(LuxboundFf, NoPointsGivesAnEmptyArray) {
  const RunResult r = run_ff(std::string(R"({"emitter": )") + kSquare + "}\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(parse(r.lines[0]), json::parse(R"({"points": []})"));
}

TEST(LuxboundFf, NormalIsNormalised) {
  const RunResult r =
      run_ff(std::string(R"({"emitter": )") + kSquare +
             R"(, "points": [[0,0,0]], "normal": [0,0,1e-300]})" + "\n" + R"({"emitter": )" +
             kSquare + R"(, "points": [[0,0,0]], "normal": [0,0,7e300]})" + "\n");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.lines.size(), 2u);
  expect_good_answer(r.lines[0]);
  expect_good_answer(r.lines[1]);
}

struct BadLine {
  std::string input;
  std::string error;  // a substring of the expected error message
};

std::string with_square(const std::string& rest) {
  return std::string(R"({"emitter": )") + kSquare + rest + "}";
}

std::vector<BadLine> bad_lines() {
  return {
      {"not json", "line: not valid JSON"},
      {R"({"emitter": [[-1,-1,1],[-1,1,1])", "line: not valid JSON"},
      {R"({"emitter": [[1e999,0,0],[0,1,0],[0,0,1]]})", "line: not valid JSON"},
      {"[1,2,3]", "line: expected a JSON object, got an array of 3"},
      {"\"emitter\"", "line: expected a JSON object, got string"},
      {"{}", "emitter: missing"},
      {R"({"emitter": "square"})", "emitter: expected an array of vertices, got string"},
      {R"({"emitter": [[-1,-1,1],[-1,"1",1],[1,1,1]]})", "emitter[1][1]: not a number"},
      {R"({"emitter": [[-1,-1,1],[-1,1],[1,1,1]]})", "emitter[1]: expected 3 numbers"},
      {R"({"emitter": [[0,0,1],[2,0,1],[0.5,0.5,1],[0,2,1]]})",
       "emitter: vertex 2 is reflex, the polygon is not convex"},
      {R"({"emitter": [[0,0,1],[2,0,1]]})", "emitter: has 2 vertices"},
      {with_square(R"(, "receiver": [[0,0,0],[1,0,0],[1,1,0],[0.5,1.5,0],[0,1,0]])"),
       "receiver: has 5 vertices, needs 3 (a triangle) or 4 (a quad)"},
      {with_square(R"(, "receiver": [[0,0,0],[1,0,0]])"), "receiver: has 2 vertices"},
      {with_square(R"(, "receiver": [[0,0,0],[1,0,0],[2,0,0]])"), "receiver: has zero area"},
      {with_square(R"(, "receiver": [[0,0,0],[1,0,0],[1,1,0.5],[0,1,0]])"),
       "off the polygon's plane"},
      {with_square(R"(, "receiver": 7)"), "receiver: expected an array of vertices"},
      {with_square(R"(, "receiver": [[0,0,0],[1,0,0],[1,1,true]])"),
       "receiver[2][2]: not a number"},
      {with_square(R"(, "points": [[0,0,0],[1,1,1],[0,0]], "normal": [0,0,1])"),
       "points[2]: expected 3 numbers"},
      {with_square(R"(, "points": {"x": 1}, "normal": [0,0,1])"), "points: expected an array"},
      {with_square(R"(, "points": [[0,0,0]])"), "normal: missing"},
      {with_square(R"(, "points": [[0,0,0]], "normal": [0,0,0])"), "normal: has zero length"},
      {with_square(R"(, "points": [[0,0,0]], "normal": [0,0,null])"), "normal[2]: not a number"},
      {with_square(R"(, "normal": [0,0,1,0])"), "normal: expected 3 numbers"},
      {with_square(R"(, "method": "fast")"), "method: unknown method \"fast\""},
      {with_square(R"(, "method": 3)"), "method: expected a string"},
      {with_square(R"(, "colour": "red")"), "unknown key \"colour\""},
  };
}

TEST(LuxboundFf, BadLinesNameTheFieldAndTheNextLineIsAnswered) {
  std::string input;
  for (const BadLine& b : bad_lines()) input += b.input + "\n" + kGood + "\n";
  const RunResult r = run_ff(input);
  EXPECT_EQ(r.exit_code, 1);
  const std::vector<BadLine> bad = bad_lines();
  ASSERT_EQ(r.lines.size(), 2 * bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(bad[i].input);
    EXPECT_NE(error_of(r.lines[2 * i]).find(bad[i].error), std::string::npos) << r.lines[2 * i];
    expect_good_answer(r.lines[2 * i + 1]);
  }
}

TEST(LuxboundFf, ExitCodeIsOneWhenAnyLineFailed) {
  EXPECT_EQ(run_ff(kGood + "\n" + kGood + "\n").exit_code, 0);
  EXPECT_EQ(run_ff(kGood + "\n{}\n" + kGood + "\n").exit_code, 1);
  EXPECT_EQ(run_ff(kGood + "\n{}\n").exit_code, 1);  // the failing line is the last
  EXPECT_EQ(run_ff("").exit_code, 0);
}

TEST(LuxboundFf, OneOutputLinePerNonBlankInputLine) {
  // Blank and whitespace-only lines, CRLF endings and an unterminated last line.
  const std::string input = "\n   \n" + kGood + "\r\n\t\n\r\n{}\n\n" + kGood + "\n" + kGood;
  const RunResult r = run_ff(input);
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.lines.size(), 4u);
  EXPECT_TRUE(r.ends_with_newline);
  expect_good_answer(r.lines[0]);
  EXPECT_NE(error_of(r.lines[1]).find("emitter"), std::string::npos);
  expect_good_answer(r.lines[2]);
  expect_good_answer(r.lines[3]);

  const RunResult empty = run_ff("\n\n  \n");
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_TRUE(empty.lines.empty());
}

TEST(LuxboundFf, LineLengthLimit) {
  const std::size_t limit = 1 << 20;
  // Exactly at the limit (padded with JSON whitespace, plus a CR): accepted.
  std::string at_limit = kGood + std::string(limit - kGood.size(), ' ');
  std::string over_limit = at_limit + " ";
  const RunResult r = run_ff(at_limit + "\r\n" + over_limit + "\n" + kGood + "\n");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.lines.size(), 3u);
  expect_good_answer(r.lines[0]);
  EXPECT_NE(error_of(r.lines[1]).find("longer than the limit of 1048576 bytes"), std::string::npos);
  expect_good_answer(r.lines[2]);
}

TEST(LuxboundFf, PointCountLimit) {
  std::string points;
  for (int i = 0; i < 100001; ++i) points += i ? ",[0,0,0]" : "[0,0,0]";
  const RunResult r =
      run_ff(with_square(R"(, "normal": [0,0,1], "points": [)" + points + "]") + "\n" + kGood);
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(error_of(r.lines[0]), "points: has 100001 points, the limit is 100000");
  expect_good_answer(r.lines[1]);
}

TEST(LuxboundFf, HostileInputNeverCrashes) {
  const std::vector<std::string> hostile = {
      std::string(200000, '['),
      std::string(100000, '[') + std::string(100000, ']'),
      "{\"emitter\": \"\xff\xfe\"}",
      std::string("{\"emi\0tter\": 1}", 15),
      "{\"\xc3\x28\": 1}",
      "-",
      "1e999999",
      "{\"emitter\": [[-1e308,-1e308,1],[-1e308,1e308,1],[1e308,1e308,1],[1e308,-1e308,1]]}",
      with_square(R"(, "points": [[1e308,-1e308,1e308]], "normal": [1e-320,0,-1e-320])"),
      with_square(R"(, "receiver": [[1e300,0,0],[0,1e300,0],[0,0,1e300]])"),
      with_square(R"(, "emitter": 1)"),  // duplicate key
  };
  std::string input;
  for (const std::string& h : hostile) input += h + "\n";
  const RunResult r = run_ff(input);
  EXPECT_GE(r.exit_code, 0) << "the process was killed";
  EXPECT_LE(r.exit_code, 1);
  ASSERT_EQ(r.lines.size(), hostile.size());
  for (const std::string& line : r.lines) {
    const json j = parse(line);
    EXPECT_TRUE(j.is_object()) << line;
  }
}

// Regression: the horizon clip once overflowed its buffer when an emitter with many vertices,
// planar only within tolerance, lay in the receiver's plane (heights alternating in sign).
TEST(LuxboundFf, ManyVertexEmitterAndAPointOnItsPlane) {
  json emitter = json::array();
  for (int i = 0; i < kMaxPolygonVertices; ++i) {
    const double t = -2 * std::numbers::pi * i / kMaxPolygonVertices;  // facing down
    emitter.push_back({std::cos(t), std::sin(t), 1 + (i % 2 == 0 ? 5e-10 : -5e-10)});
  }
  const double z = 1 + 5e-10 - 1e-12;
  const json point_line = {{"emitter", emitter}, {"points", {{0, 0, z}}}, {"normal", {0, 0, 1}}};
  const json receiver_line = {
      {"emitter", emitter},
      {"receiver", {{-0.5, -0.5, z}, {0.5, -0.5, z}, {0.5, 0.5, z}, {-0.5, 0.5, z}}}};
  const RunResult r = run_ff(point_line.dump() + "\n" + receiver_line.dump() + "\n");
  EXPECT_EQ(r.exit_code, 0) << "-1: killed by a signal";
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_TRUE(parse(r.lines[0]).contains("points")) << r.lines[0];
  EXPECT_TRUE(parse(r.lines[1]).contains("bounds")) << r.lines[1];
}

TEST(LuxboundFf, HelpAndArguments) {
  const RunResult help = run_ff("", "--help");
  EXPECT_EQ(help.exit_code, 0);
  std::string text;
  for (const std::string& l : help.lines) text += l + "\n";
  for (const char* word :
       {"emitter", "receiver", "points", "normal", "method", "exhaustive", "lischinski",
        "linear_error", "guaranteed", "\"error\"", "1 MiB", "100000", "Exit status"}) {
    EXPECT_NE(text.find(word), std::string::npos) << word;
  }
  EXPECT_EQ(run_ff(kGood + "\n", "--frobnicate 2>/dev/null").exit_code, 2);
}

// A running luxbound-ff with pipes on stdin and stdout, for checking that every answer is
// flushed as soon as its line is read.
class Interactive {
 public:
  Interactive() {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    for (int fd : {in[0], in[1], out[0], out[1]}) posix_spawn_file_actions_addclose(&actions, fd);
    char* argv[] = {const_cast<char*>(kBinary), nullptr};
    if (posix_spawn(&pid_, kBinary, &actions, nullptr, argv, environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    close(in[0]);
    close(out[1]);
    to_child_ = in[1];
    from_child_ = out[0];
  }
  ~Interactive() {
    close_input();
    if (from_child_ >= 0) close(from_child_);
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  bool send(const std::string& s) {
    return write(to_child_, s.data(), s.size()) == static_cast<ssize_t>(s.size());
  }
  // The next output line, or "<timeout>" if none arrives within 20 s.
  std::string receive_line() {
    std::string line;
    for (char c;;) {
      pollfd p{from_child_, POLLIN, 0};
      if (poll(&p, 1, 20000) <= 0) return "<timeout>";
      if (read(from_child_, &c, 1) != 1) return "<eof>";
      if (c == '\n') return line;
      line.push_back(c);
    }
  }
  void close_input() {
    if (to_child_ >= 0) close(to_child_);
    to_child_ = -1;
  }
  int wait() {
    int status = 0;
    const pid_t pid = pid_;
    pid_ = -1;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
  }

 private:
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
};

TEST(LuxboundFf, AnswersEachLineBeforeTheNextArrives) {
  std::signal(SIGPIPE, SIG_IGN);
  Interactive ff;
  ASSERT_TRUE(ff.started());
  ASSERT_TRUE(ff.send(kGood + "\n"));
  expect_good_answer(ff.receive_line());
  ASSERT_TRUE(ff.send("\n{\"emitter\": 1}\n"));
  EXPECT_NE(error_of(ff.receive_line()).find("emitter"), std::string::npos);
  ASSERT_TRUE(ff.send(kGood + "\n"));
  expect_good_answer(ff.receive_line());
  ff.close_input();
  EXPECT_EQ(ff.receive_line(), "<eof>");
  EXPECT_EQ(ff.wait(), 1);
}

}  // namespace
}  // namespace luxbound
