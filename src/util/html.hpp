#pragma once
// Text inside HTML pages the project writes (the figure set's page, image-hash reports).
#include <string>

namespace toptrace {

// `text` with &, <, > and " escaped, for element content and attribute values.
std::string html_escape(const std::string& text);

}  // namespace toptrace
