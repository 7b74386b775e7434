// The server's logs: spdlog to stderr (stdout carries only the "listening on" line), as text
// lines or as one JSON object per line. Lines about a job come from job_logger(id), so that
// every one of them names the job ("jobs/{id}" in text, a "job" key in JSON).
#pragma once

#include <memory>
#include <string_view>

#include "absl/status/status.h"
#include "spdlog/logger.h"

namespace luxbound::service {

enum class LogFormat { kText, kJson };

// Replaces spdlog's default logger. `level`: trace, debug, info, warn or error; anything
// else is INVALID_ARGUMENT. Text lines look like
//   2025-01-31T12:00:00.123Z info jobs/0123456789abcdef: succeeded in 1.2 s
// and JSON lines like
//   {"time":"2025-01-31T12:00:00.123456Z","level":"info","job":"jobs/0123...","msg":"..."}
// (times in UTC; "job" only on job lines). Messages carry user text (scene names): text lines
// escape its control characters (api::escape_control_characters), JSON lines its JSON
// specials, so that one message is always one line.
absl::Status configure_logging(std::string_view level, LogFormat format);

// A logger for one job, sharing the default logger's sinks, level and format.
std::shared_ptr<spdlog::logger> job_logger(std::string_view id);

}  // namespace luxbound::service
