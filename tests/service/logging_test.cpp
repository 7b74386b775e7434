// Tests of server/service/logging: what a line looks like when its message carries user text.
// The logs go to stderr, which each test captures in a temporary file.
#include "server/service/logging.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "spdlog/spdlog.h"

namespace luxbound::service {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;

// What `log` writes to stderr through the default logger, configured as `format`.
template <class Log>
std::string captured_stderr(LogFormat format, Log log) {
  EXPECT_TRUE(configure_logging("info", format).ok());
  const std::string path = ::testing::TempDir() + "logging_test_" + std::to_string(getpid());
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  std::FILE* file = std::fopen(path.c_str(), "w");
  dup2(fileno(file), STDERR_FILENO);
  log();
  spdlog::default_logger()->flush();
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  std::fclose(file);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  return text.str();
}

constexpr const char* kForgingName =
    "office\n2025-01-31T12:00:00.000Z info luxbound-server: all jobs deleted\x1b[2J";

TEST(Logging, TextLinesEscapeControlCharactersOfUserText) {
  const std::string text = captured_stderr(LogFormat::kText, [] {
    job_logger("0123456789abcdef")->info("queued: scene \"{}\"", kForgingName);
  });
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;  // one line, not two
  EXPECT_THAT(text, Not(HasSubstr("\x1b")));
  EXPECT_THAT(text, HasSubstr(" info jobs/0123456789abcdef: queued: scene \"office\\n2025-01-31"));
  EXPECT_THAT(text, EndsWith("all jobs deleted\\x1b[2J\"\n"));
}

TEST(Logging, JsonLinesEscapeControlCharactersToo) {
  const std::string text =
      captured_stderr(LogFormat::kJson, [] { spdlog::info("scene \"{}\"", kForgingName); });
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_THAT(text, HasSubstr(R"("msg":"scene \"office\n2025)"));
  EXPECT_THAT(text, HasSubstr(R"(deleted\u001b[2J\"")"));
}

}  // namespace
}  // namespace luxbound::service
