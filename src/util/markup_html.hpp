#pragma once
// The markup of util/markup.hpp in the page (HTML) and as plain text made safe for it.
#include <string>
#include <string_view>

namespace toptrace {

// `text` as HTML, as the pictures draw it: each run html-escaped, sub- and superscripts in
// <sub>/<sup>, bold in <b>, italic in <i>; a text that is not valid markup escaped as it stands.
std::string markup_to_html(std::string_view text);

// `text` with \ _ ^ { } escaped, so that as markup it draws as written (a default title made of
// a scene's keys, psi_dot0, is text, not markup).
std::string escape_markup(std::string_view text);

}  // namespace toptrace
