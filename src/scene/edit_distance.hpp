#pragma once
// Nearest-name suggestions for misspelt keys and values ("did you mean 'mass'?").
#include <span>
#include <string_view>

namespace toptrace::scene {

// Levenshtein distance: insertions, deletions and substitutions, each costing 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is close enough to be a plausible typo (distance at
// most max(2, |word|/3)) or `word` (3+ characters) starts one ("awake" → "awakened"); empty
// otherwise.
std::string_view nearest_name(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace toptrace::scene
