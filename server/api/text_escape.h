// User text (scene names, ids, file lines) made safe to print in a terminal table or a
// line-based log: a newline in a scene name must not forge a log line, nor an ANSI escape
// sequence clear someone's screen.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace luxbound::api {

// `text` with every control character escaped: \n, \r and \t as such, other C0 controls and
// DEL as \xNN, C1 controls (U+0080 to U+009F, which some terminals obey as escapes) as \uNNNN,
// and each byte of invalid UTF-8 as \xNN. Everything else, backslashes included, is kept, so
// that ordinary names print unchanged.
std::string escape_control_characters(std::string_view text);

// Bytes of the valid UTF-8 sequence at text[i] (no overlong forms, no surrogates), else 0.
// `i` must be < text.size().
size_t utf8_sequence_length(std::string_view text, size_t i);

}  // namespace luxbound::api
