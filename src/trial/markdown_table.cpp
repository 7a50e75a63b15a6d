#include "binpick/trial/markdown_table.hpp"

#include <algorithm>
#include <utility>

namespace binpick::trial {
namespace {

std::vector<std::string> escaped(const std::vector<std::string>& row) {
  std::vector<std::string> out;
  out.reserve(row.size());
  for (const auto& c : row) out.push_back(md_cell(c));
  return out;
}

}  // namespace

std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) {
    if ((c & 0xC0) != 0x80) ++n;
  }
  return n;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

MdTable::MdTable(std::vector<std::string> header, std::vector<bool> right)
    : header_(std::move(header)), right_(std::move(right)) {
  right_.resize(header_.size(), false);
}

void MdTable::add(std::vector<std::string> row) {
  row.resize(header_.size());
  rows_.push_back(std::move(row));
}

std::string MdTable::str() const {
  std::vector<std::vector<std::string>> cells;
  cells.push_back(escaped(header_));
  for (const auto& row : rows_) cells.push_back(escaped(row));
  std::vector<std::size_t> width(header_.size(), 3);
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
  }
  std::string s = render(cells[0], width);
  s += '|';
  for (std::size_t c = 0; c < width.size(); ++c) {
    s += ' ' + std::string(width[c] - (right_[c] ? 1 : 0), '-') + (right_[c] ? ":" : "") + " |";
  }
  s += '\n';
  for (std::size_t r = 1; r < cells.size(); ++r) s += render(cells[r], width);
  return s;
}

std::string MdTable::render(const std::vector<std::string>& row, const std::vector<std::size_t>& width) const {
  std::string s = "|";
  for (std::size_t c = 0; c < row.size(); ++c) {
    const std::string pad(width[c] - display_width(row[c]), ' ');
    s += ' ' + (right_[c] ? pad + row[c] : row[c] + pad) + " |";
  }
  return s + '\n';
}

}  // namespace binpick::trial
