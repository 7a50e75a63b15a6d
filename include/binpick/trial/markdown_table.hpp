// A Markdown pipe table with its columns padded, so that it reads in a
// terminal as well as it renders on GitHub: the results pages' tables.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace binpick::trial {

/// Display width of UTF-8 text: code points, not bytes ("±", "—", "†").
std::size_t display_width(const std::string& s);

/// A cell's text with "|" escaped and line breaks as spaces.
std::string md_cell(const std::string& s);

/// `right` marks right-aligned (number) columns.
class MdTable {
 public:
  MdTable(std::vector<std::string> header, std::vector<bool> right);
  void add(std::vector<std::string> row);
  bool empty() const { return rows_.empty(); }
  std::string str() const;

 private:
  std::string render(const std::vector<std::string>& row, const std::vector<std::size_t>& width) const;
  std::vector<std::string> header_;
  std::vector<bool> right_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace binpick::trial
