// HTML for the results page (results/index.html): Markdown rendered by
// cmark-gfm, GitHub's CommonMark with its table extension (Debian's
// libcmark-gfm-dev), so the page shows tables.md's tables from the same text.
#pragma once

#include <string>

namespace binpick::io {

/// `markdown` as HTML (GitHub-flavoured: tables, strikethrough, autolinks).
/// Raw HTML in it (tables.md's comments) is left out, not passed through.
std::string markdown_to_html(const std::string& markdown);

/// `text` with &, <, >, " and ' as character references: safe in an element
/// or a quoted attribute.
std::string html_escape(const std::string& text);

}  // namespace binpick::io
