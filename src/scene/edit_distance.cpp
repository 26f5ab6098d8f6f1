#include "scene/edit_distance.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <vector>

namespace toptrace::scene {
namespace {

// Words that name a quantity on their own: a key made of these means something, it is no typo.
constexpr std::array<std::string_view, 24> kQuantityWords = {
    "alpha", "beta",  "gamma",   "delta", "epsilon", "zeta", "eta",     "theta",
    "iota",  "kappa", "lambda",  "mu",    "nu",      "xi",   "omicron", "rho",
    "sigma", "tau",   "upsilon", "phi",   "chi",     "psi",  "omega",   "dot"};

// Lower-case words of a key: split at '_' (and any other non-alphanumeric) and between letters
// and digits.
std::vector<std::string> words_of(std::string_view key) {
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (const char raw : key) {
    const auto c = static_cast<unsigned char>(raw);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!word.empty() &&
        (std::isdigit(c) != 0) != (std::isdigit(static_cast<unsigned char>(word.back())) != 0))
      flush();
    word += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

bool names_a_quantity(const std::string& word) {
  if (std::isdigit(static_cast<unsigned char>(word.front()))) return true;
  return std::find(kQuantityWords.begin(), kQuantityWords.end(), word) != kQuantityWords.end();
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic-programming table at a time.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string_view nearest_name(std::string_view word, std::span<const std::string_view> candidates) {
  if (word.size() >= 3)
    for (std::string_view c : candidates)
      if (c.size() > word.size() && c.substr(0, word.size()) == word) return c;
  std::string_view best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace toptrace::scene

namespace toptrace::scene {

std::vector<std::string_view> misspelt_key_candidates(
    std::string_view word, std::span<const std::string_view> candidates) {
  const std::vector<std::string> words = words_of(word);
  for (std::string_view c : candidates)  // the same words: another case or separator
    if (words_of(c) == words) return {c};
  if (!words.empty() && std::all_of(words.begin(), words.end(), names_a_quantity)) return {};
  std::vector<std::string_view> out;
  if (word.size() >= 3)  // a beginning of one or two keys
    for (std::string_view c : candidates)
      if (c.size() > word.size() && c.substr(0, word.size()) == word && out.size() < 2)
        out.push_back(c);
  if (!out.empty()) return out;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      out = {c};
      best_distance = d;
    } else if (d == best_distance && out.size() == 1) {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace toptrace::scene
