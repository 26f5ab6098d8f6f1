#pragma once
// Text inside HTML pages the project writes (the figure set's page, a sweep's index.html,
// image-hash reports). Every string that goes into a page passes this one function: a name,
// a path or a message read from a file is text, never markup.
#include <string>

namespace toptrace {

// `text` with &, <, >, " and ' escaped, for element content and attribute values (quoted with
// either quote).
std::string html_escape(const std::string& text);

}  // namespace toptrace
