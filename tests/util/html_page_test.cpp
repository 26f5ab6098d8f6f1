// The one page skeleton: the exact bytes every page starts and ends with, and text escaped.
#include "util/html_page.hpp"

#include <gtest/gtest.h>

namespace toptrace {
namespace {

TEST(HtmlPage, TheSkeletonAroundTheBodyIsExactlyThis) {
  const std::string page = html_page({"A title", "A heading", "p{margin:0}", "<p>body</p>\n"});
  EXPECT_EQ(page,
            "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            "<title>A title</title>\n<style>p{margin:0}</style>\n</head>\n<body>\n"
            "<h1>A heading</h1>\n<p>body</p>\n</body>\n</html>\n");
}

TEST(HtmlPage, TitleAndHeadingAreTextTheStyleAndBodyMarkup) {
  const std::string page =
      html_page({"<script>x</script>", "a & b \"c\"", "a>b{}", "<em>kept</em>"});
  EXPECT_NE(page.find("<title>&lt;script&gt;x&lt;/script&gt;</title>"), std::string::npos);
  EXPECT_NE(page.find("<h1>a &amp; b &quot;c&quot;</h1>"), std::string::npos);
  EXPECT_NE(page.find("<style>a>b{}</style>"), std::string::npos);
  EXPECT_NE(page.find("<em>kept</em></body>"), std::string::npos);
  EXPECT_EQ(page.find("<script>"), std::string::npos);
}

}  // namespace
}  // namespace toptrace
