#pragma once
// Nearest-name suggestions for misspelt keys and values ("did you mean 'mass'?").
#include <span>
#include <string_view>
#include <vector>

namespace toptrace::scene {

// Levenshtein distance: insertions, deletions and substitutions, each costing 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is close enough to be a plausible typo (distance at
// most max(2, |word|/3)) or `word` (3+ characters) starts one ("awake" → "awakened"); empty
// otherwise.
std::string_view nearest_name(std::string_view word, std::span<const std::string_view> candidates);

// The keys among `candidates` that `word`, an unknown key, could be a misspelling of: the
// nearest by nearest_name's rule, or the two nearest where they tie ("pi_dot": phi_dot or
// psi_dot). None when `word` is a name of another meaning: made only of whole words that name
// quantities — the Greek letters (but pi), "dot" and numbers — in another order or number than
// a candidate (phi_dot is not psi_dot misspelt, nor theta theta_dot). Words are split at '_' and
// between letters and digits, and compared without case.
std::vector<std::string_view> misspelt_key_candidates(std::string_view word,
                                                      std::span<const std::string_view> candidates);

}  // namespace toptrace::scene
