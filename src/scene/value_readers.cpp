#include "scene/value_readers.hpp"

#include <cmath>
#include <limits>

#include "options/checks.hpp"
#include "options/image_size.hpp"
#include "options/names.hpp"
#include "scene/edit_distance.hpp"
#include "util/angles.hpp"

namespace toptrace::scene {
namespace {

constexpr std::string_view kColorExpected =
    "a colour: \"#rrggbb\", \"#rrggbbaa\", or [r, g, b] / [r, g, b, a] with each in 0..1";
constexpr std::string_view kSizeExpected =
    "an image size \"WIDTHxHEIGHT\" such as \"1280x720\", or [1280, 720]";

// How many of `unit` make one SI unit: the angles users read in degrees, SI otherwise.
double per_si(std::string_view unit) {
  return unit == "deg" || unit == "deg/s" ? kDegPerRad : 1.0;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Why `text` is not "#rrggbb" / "#rrggbbaa" (empty when it is one), and its value.
std::string parse_hex_color(std::string_view text, Color& out) {
  if (text.empty() || text.front() != '#')
    return "not starting with '#'; colour names are not known";
  const std::string_view digits = text.substr(1);
  if (digits.size() != 6 && digits.size() != 8)
    return std::to_string(digits.size()) + " hex digits after '#', expected 6 or 8";
  float channel[4] = {0, 0, 0, 1};
  for (std::size_t i = 0; i < digits.size(); i += 2) {
    const int hi = hex_digit(digits[i]), lo = hex_digit(digits[i + 1]);
    if (hi < 0 || lo < 0) {
      std::string problem = "'";
      (problem += hi < 0 ? digits[i] : digits[i + 1]) += "' is not a hex digit";
      return problem;
    }
    channel[i / 2] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  out = Color(channel[0], channel[1], channel[2], channel[3]);
  return {};
}

}  // namespace

std::optional<double> optional_bounded(const TableReader& t, std::string_view key, Quantity q,
                                       const options::Range& r) {
  const std::optional<double> si = t.optional_number(key, q);
  if (!si) return std::nullopt;
  const double factor = per_si(r.unit);
  const double x = *si * factor;
  const options::Problem problem = options::check_range(key, x, r);
  if (!problem) return x;
  std::string message = *problem;
  if (factor != 1 && !t.node(key)->is_string())
    message += " (a plain number is in " + std::string(si_unit(q)) + "; for " +
               std::string(r.unit) + " write \"" + format_number(*si) + " " + std::string(r.unit) +
               "\")";
  t.fail(key, message);
}

std::optional<std::int64_t> optional_integer_in(const TableReader& t, std::string_view key,
                                                std::int64_t lo, std::int64_t hi) {
  const std::string expected =
      "an integer " + std::to_string(lo) + " <= " + std::string(key) + " <= " + std::to_string(hi);
  const toml::node* n = t.node(key);
  if (n && !n->is_integer()) t.fail_found(key, expected);
  const std::optional<std::int64_t> x = t.optional_integer(key);
  if (x && (*x < lo || *x > hi))
    t.fail(key, "found " + std::to_string(*x) + ", expected " + expected);
  return x;
}

std::optional<std::size_t> optional_choice(const TableReader& t, std::string_view key,
                                           std::span<const std::string_view> names) {
  const std::string list = options::quoted_list(names);
  const toml::node* n = t.node(key);
  if (n && !n->is_string()) t.fail_found(key, "one of: " + list);
  const std::optional<std::string> text = t.optional_string(key);
  if (!text) return std::nullopt;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == *text) return i;
  std::string message = "found \"" + *text + "\", expected one of: " + list;
  const std::string_view near = nearest_name(*text, names);
  if (!near.empty()) ((message += " (did you mean \"") += near) += "\"?)";
  t.fail(key, message);
}

Color color_from(const TableReader& t, const toml::node& node, const std::string& path) {
  const auto refuse = [&t](const toml::node& at, const std::string& at_path,
                           const std::string& message) { t.fail_node(at, at_path, message); };
  if (const std::optional<std::string_view> text = node.value<std::string_view>()) {
    Color c;
    const std::string problem = parse_hex_color(*text, c);
    if (!problem.empty())
      refuse(node, path,
             "found " + describe_node(node) + " (" + problem + "), expected " +
                 std::string(kColorExpected));
    return c;
  }
  const toml::array* a = node.as_array();
  if (!a || (a->size() != 3 && a->size() != 4))
    t.fail_node(node, path,
                "found " + describe_node(node) + ", expected " + std::string(kColorExpected));
  float channel[4] = {0, 0, 0, 1};
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    const std::string e_path = path + "[" + std::to_string(i) + "]";
    if (!e.is_number())
      refuse(e, e_path, "found " + describe_node(e) + ", expected a number in 0..1");
    const double x = *e.value<double>();
    if (!(x >= 0 && x <= 1))
      refuse(e, e_path,
             "found " + format_number(x) +
                 ", expected 0 <= component <= 1 (for 0..255 values write \"#rrggbb\")");
    channel[i] = static_cast<float>(x);
  }
  return Color(channel[0], channel[1], channel[2], channel[3]);
}

std::optional<Color> optional_color(const TableReader& t, std::string_view key) {
  const toml::node* n = t.node(key);
  if (!n) return std::nullopt;
  return color_from(t, *n, t.key_path(key));
}

std::optional<options::ImageSize> optional_image_size(const TableReader& t, std::string_view key) {
  const toml::node* n = t.node(key);
  if (!n) return std::nullopt;
  // A string by the rule of --size, refused in its words.
  if (const std::optional<std::string_view> text = n->value<std::string_view>()) {
    options::ImageSize size;
    if (const options::Problem problem = options::parse_image_size(*text, size))
      t.fail(key, *problem);
    return size;
  }
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer())
    t.fail_found(key, kSizeExpected);
  const std::int64_t w = *(*a)[0].value<std::int64_t>(), h = *(*a)[1].value<std::int64_t>();
  if (const options::Problem problem = options::check_image_size(w, h)) t.fail(key, *problem);
  return options::ImageSize{static_cast<int>(w), static_cast<int>(h)};
}

std::optional<glm::dvec3> optional_dvec3(const TableReader& t, std::string_view key, bool nonzero) {
  const std::optional<Vector3> v = t.optional_vector3(key, Quantity::Dimensionless);
  if (!v) return std::nullopt;
  const glm::dvec3 out((*v)[0], (*v)[1], (*v)[2]);
  if (nonzero && out == glm::dvec3(0.0))
    t.fail(key, "found [0, 0, 0], expected a non-zero direction [x, y, z]");
  return out;
}

}  // namespace toptrace::scene
