// A plain-text table for the terminal: columns padded to their widest cell.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace luxbound::client {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);
  // Cells hold ids from the scene: their control characters are escaped.
  void add(std::vector<std::string> row);
  // Each row indented by two spaces, widths counted in UTF-8 code points (the ranges' en dash).
  void print(std::ostream& out) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace luxbound::client
