// Strict checks of OBJ and MTL text, line by line, before tinyobjloader reads it. The reader
// is lenient where an import must not be: it reads "nan", "inf" and "abc" as numbers (0 or
// non-finite), fills a missing coordinate with 0, wraps vertex indices of 2^31 and more, and
// drops faces of fewer than 3 vertices without saying where. These checks turn each of those
// into an error (or, for short faces, a warning) that names the line.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace luxbound::client {

struct ObjTextCheck {
  // Faces of 1 or 2 vertices, which the reader drops: one warning each (the first few), e.g.
  // "line 7: skipped face \"f 1 2\": 2 vertices, a face needs at least 3".
  std::vector<std::string> warnings;
  int short_faces = 0;
};

// Checks the OBJ text of the file `path` (used in messages only). INVALID_ARGUMENT, with a
// message "{path}: line {n}: ...", for the first of:
// - a `v` line without 3 coordinates, or with a token that is not a finite number
//   (std::from_chars syntax, an optional leading '+');
// - an `f` vertex reference that is not an integer, is 0, or lies outside the file's vertices
//   (positive: 1 to the number of `v` lines; negative: back to the first vertex before it).
absl::StatusOr<ObjTextCheck> check_obj_text(std::string_view text, std::string_view path);

// Checks the MTL text of the file `path`: each `Kd` and `Ke` line must hold exactly three
// finite numbers (r g b); INVALID_ARGUMENT "{path}: line {n}: ..." for the first that does not.
absl::Status check_mtl_text(std::string_view text, std::string_view path);

// An `mtllib` file name, which must name a file in the OBJ file's folder or below it: not an
// absolute path and no ".." that leaves the folder (checked on the text, symbolic links are
// not followed). INVALID_ARGUMENT otherwise.
absl::Status check_mtl_name(std::string_view name);

}  // namespace luxbound::client
