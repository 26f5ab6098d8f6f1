#pragma once
// The skeleton of every HTML page toptrace writes (the figure set's index.html, a sweep's
// index.html, the image-hash reports): doctype, language, the head with its title and style,
// the body's <h1>. Text goes through html_escape (html.hpp); markup is passed as it is.
#include <string>

namespace toptrace {

struct HtmlPage {
  std::string title;      // text, in <title>
  std::string heading;    // text, the <h1>
  std::string style;      // CSS, in <style>
  std::string body_html;  // markup, after the <h1>
};

// "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\"
// content=\"width=device-width, initial-scale=1\">\n<title>TITLE</title>\n<style>STYLE</style>\n
// </head>\n<body>\n<h1>HEADING</h1>\n" BODY "</body>\n</html>\n".
std::string html_page(const HtmlPage& page);

}  // namespace toptrace
