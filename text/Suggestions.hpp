#pragma once
// "Did you mean ..." for a misspelt name (worlds, key paths, gains, cases, results columns, plot
// panels): the one place that decides which candidate is a likely typo.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace slungsim {

/// Levenshtein distance (insertions, deletions, substitutions).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate `word` most likely stands for, or "" when none is close: a candidate that is
/// `word` with a dotted section in front ("rod_length_m" for "payload.rod_length_m"), else the
/// nearest by edit distance if at most a third of the longer word changed (at least two edits
/// allowed).
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'x'?" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

/// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace slungsim
