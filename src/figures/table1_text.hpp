#pragma once
// Table 1 of the paper as `toptrace table1` prints it and the figure set writes it: Markdown,
// CSV and JSON (non-finite numbers as null), and the rows of the page's HTML table.
#include <string>
#include <vector>

#include "physics/table1.hpp"

namespace toptrace::figures {

std::string table1_markdown(const std::vector<physics::Table1Row>& rows);
std::string table1_csv(const std::vector<physics::Table1Row>& rows);
std::string table1_json(const std::vector<physics::Table1Row>& rows);
// A <table> for index.html: flagged printed values highlighted, with the reason as a tooltip.
std::string table1_html(const std::vector<physics::Table1Row>& rows);

}  // namespace toptrace::figures
