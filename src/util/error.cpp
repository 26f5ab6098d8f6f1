#include "util/error.hpp"

namespace toptrace {

void require_input(bool condition, const std::string& message) {
  if (!condition) throw InputError(message);
}

}  // namespace toptrace
