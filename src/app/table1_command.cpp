#include "app/table1_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <sstream>
#include <string>

#include "app/exit_codes.hpp"
#include "figures/table1_text.hpp"
#include "physics/table1.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::app {

int Table1Command::run(const Table1Flags& o) {
  const auto rows = physics::compute_table1();
  const std::string text = o.format == "csv"    ? figures::table1_csv(rows)
                           : o.format == "json" ? figures::table1_json(rows)
                                                : figures::table1_markdown(rows);
  if (o.output.empty()) {
    std::cout << text;
    return kExitSuccess;
  }
  write_file_atomically(
      o.output, [&](std::ostream& out) { out << text; }, "-o");
  return kExitSuccess;
}

}  // namespace toptrace::app
