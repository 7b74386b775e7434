#include "server/service/logging.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "server/api/text_escape.h"
#include "server/service/job_id.h"
#include "spdlog/pattern_formatter.h"
#include "spdlog/sinks/stdout_sinks.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {
namespace {

constexpr std::string_view kServerLoggerName = "luxbound-server";

void append(std::string_view text, spdlog::memory_buf_t& dest) {
  dest.append(text.data(), text.data() + text.size());
}

void append_json_escaped(spdlog::string_view_t text, spdlog::memory_buf_t& dest) {
  for (const char c : text) {
    switch (c) {
      case '"':
        append("\\\"", dest);
        break;
      case '\\':
        append("\\\\", dest);
        break;
      case '\n':
        append("\\n", dest);
        break;
      case '\t':
        append("\\t", dest);
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          const std::string escaped = absl::StrFormat("\\u%04x", c);
          append(escaped, dest);
        } else {
          dest.push_back(c);
        }
    }
  }
}

// %* in a pattern: the message, escaped for a JSON string.
class JsonMessageFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    append_json_escaped(msg.payload, dest);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<JsonMessageFlag>();
  }
};

// %* in a text pattern: the message with its control characters escaped, so that a newline
// in a scene name cannot forge a log line, nor an escape sequence reach a terminal.
class TextMessageFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    append(api::escape_control_characters(std::string_view(msg.payload.data(), msg.payload.size())),
           dest);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<TextMessageFlag>();
  }
};

// %& in a pattern: `"job":"jobs/...",` on lines of a job logger, nothing on the others.
class JsonJobFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    const std::string_view name(msg.logger_name.data(), msg.logger_name.size());
    if (!name.starts_with("jobs/")) return;
    append("\"job\":\"", dest);
    append_json_escaped(msg.logger_name, dest);
    append("\",", dest);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<JsonJobFlag>();
  }
};

}  // namespace

absl::Status configure_logging(std::string_view level, LogFormat format) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(std::string(level));
  // from_str maps anything unknown to "off"; only the five documented names are accepted.
  if (level != "trace" && level != "debug" && level != "info" && level != "warn" &&
      level != "error") {
    return absl::InvalidArgumentError(absl::StrCat(
        "log level \"", std::string(level), "\" is not one of trace, debug, info, warn, error"));
  }
  auto formatter = std::make_unique<spdlog::pattern_formatter>(spdlog::pattern_time_type::utc);
  if (format == LogFormat::kJson) {
    formatter->add_flag<JsonMessageFlag>('*').add_flag<JsonJobFlag>('&').set_pattern(
        R"({"time":"%Y-%m-%dT%H:%M:%S.%fZ","level":"%l",%&"msg":"%*"})");
  } else {
    formatter->add_flag<TextMessageFlag>('*').set_pattern("%Y-%m-%dT%H:%M:%S.%eZ %l %n: %*");
  }
  auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  sink->set_formatter(std::move(formatter));
  auto logger = std::make_shared<spdlog::logger>(std::string(kServerLoggerName), sink);
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::trace);  // every line: logs must survive a kill -9
  spdlog::set_default_logger(std::move(logger));
  return absl::OkStatus();
}

std::shared_ptr<spdlog::logger> job_logger(std::string_view id) {
  return spdlog::default_logger()->clone(job_name(id));
}

}  // namespace luxbound::service
