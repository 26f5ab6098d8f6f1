#pragma once
// SceneVariant's inside, for the scene layer's .cpp files (toml++): each dotted key with a copy
// of the TOML value (which keeps the file, line and column it was written at).
#include <toml++/toml.h>

#include <memory>
#include <string>
#include <vector>

#include "scene/scene_variant.hpp"
#include "scene/toml_reader.hpp"

namespace toptrace::scene {

struct SceneVariant::Impl {
  struct Setting {
    std::string key;                          // dotted: "initial.psi_dot"
    std::shared_ptr<const toml::node> value;  // a copy (toml++ copies drop their place)
    std::vector<Origin> origins;              // where value and each value inside it were
                                              // written, depth first (see for_each_node)
    std::string where;                        // "file:line:column: figure.vary" for messages
  };
  std::vector<Setting> settings;
};

// A setting of `key` to `value` as written in `file`: copies it and remembers its places.
SceneVariant::Impl::Setting make_setting(std::string key, const toml::node& value,
                                         const std::string& file, std::string where);

// Sets every key of `variant` in `document`, creating tables on the way; InputError when a key
// runs through a value that is not a table ("initial.omega.x" with omega an array). Returns
// where each value set was written, for the readers' messages.
Origins apply_variant(toml::table& document, const SceneVariant& variant);

}  // namespace toptrace::scene
