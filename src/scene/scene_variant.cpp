#include "scene/scene_variant.hpp"

#include <sstream>

#include "scene/scene_variant_impl.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// `node` and every value inside it, depth first, in the same order for a node and its copy.
template <typename Node, typename F>
void for_each_node(Node& node, const F& f) {
  f(node);
  if (auto* table = node.as_table())
    for (auto&& [key, value] : *table) for_each_node(value, f);
  else if (auto* array = node.as_array())
    for (auto& value : *array) for_each_node(value, f);
}

}  // namespace

SceneVariant::SceneVariant() : impl_(std::make_shared<Impl>()) {}
SceneVariant::SceneVariant(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
SceneVariant::~SceneVariant() = default;
SceneVariant::SceneVariant(const SceneVariant&) = default;
SceneVariant& SceneVariant::operator=(const SceneVariant&) = default;

bool SceneVariant::empty() const {
  return impl_->settings.empty();
}

std::vector<std::string> SceneVariant::keys() const {
  std::vector<std::string> keys;
  for (const Impl::Setting& s : impl_->settings) keys.push_back(s.key);
  return keys;
}

std::string SceneVariant::describe() const {
  std::string text;
  for (const Impl::Setting& s : impl_->settings) {
    if (!text.empty()) text += ", ";
    text += s.key + " = " + toml_value_text(*s.value);
  }
  return text;
}

std::string SceneVariant::values() const {
  std::string text;
  for (const Impl::Setting& s : impl_->settings) {
    if (!text.empty()) text += ", ";
    const std::optional<std::string_view> plain = s.value->value<std::string_view>();
    text += plain ? std::string(*plain) : toml_value_text(*s.value);
  }
  return text;
}

SceneVariant::Impl::Setting make_setting(std::string key, const toml::node& value,
                                         const std::string& file, std::string where) {
  SceneVariant::Impl::Setting s{std::move(key), nullptr, {}, std::move(where)};
  value.visit(
      [&s](const auto& n) { s.value = std::make_shared<std::remove_cvref_t<decltype(n)>>(n); });
  for_each_node(value, [&](const toml::node& n) { s.origins.push_back({file, n.source().begin}); });
  return s;
}

Origins apply_variant(toml::table& document, const SceneVariant& variant) {
  Origins origins;
  for (const SceneVariant::Impl::Setting& s : variant.impl().settings) {
    const std::vector<std::string> parts = split_dots(s.key);
    toml::table* table = &document;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      toml::node* next = table->get(parts[i]);
      if (!next) {
        next = &table->insert_or_assign(parts[i], toml::table{}).first->second;
        // A table the setting made is where the setting was written: a refusal of it (a key
        // it lacks, a cross-check) points into the sweep or figure file, not at line 1 of the
        // scene.
        if (!s.origins.empty()) origins[next] = s.origins.front();
      }
      table = next->as_table();
      require_input(table != nullptr, s.where + ": \"" + s.key + "\": found a value at '" +
                                          parts[i] +
                                          "' that is not a table, expected a key inside a table");
    }
    s.value->visit([&](const auto& value) { table->insert_or_assign(parts.back(), value); });
    std::size_t i = 0;
    for_each_node(*table->get(parts.back()), [&](const toml::node& n) {
      if (i < s.origins.size()) origins[&n] = s.origins[i++];
    });
  }
  return origins;
}

}  // namespace toptrace::scene
