#pragma once
// `toptrace hash IMAGE... [--format text|json]` and `toptrace hash --compare A B`: exact and
// perceptual hashes of PNGs, and how two PNGs differ (algorithms: src/media/image_hash.hpp).
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace toptrace::app {

struct HashOptions {
  std::vector<std::string> images;  // PNG files
  std::string format = "text";      // "text" or "json"
  bool compare = false;             // compare images[0] with images[1]
  int threshold = 8;                // levels: a pixel differs when a channel differs by more
  std::string diff_png;             // --compare: where to write the diff image ("" = nowhere)
};

// Registers `hash` on `root`.
void add_hash_command(CLI::App& root);

// What the command does, writing its report to `out`. Throws InputError for unreadable
// PNGs, sizes that differ under --compare, or a wrong number of images.
void run_hash(const HashOptions& options, std::ostream& out);

}  // namespace toptrace::app
