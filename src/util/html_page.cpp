#include "util/html_page.hpp"

#include "util/html.hpp"

namespace toptrace {

std::string html_page(const HtmlPage& page) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         html_escape(page.title) + "</title>\n<style>" + page.style +
         "</style>\n</head>\n<body>\n<h1>" + html_escape(page.heading) + "</h1>\n" +
         page.body_html + "</body>\n</html>\n";
}

}  // namespace toptrace
