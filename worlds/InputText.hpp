#pragma once
// Checks and wording for text the user typed: UTF-8 validity, printable echoes of bad bytes, and
// (from text/Suggestions.hpp) "did you mean ..." suggestions by edit distance.

#include <string>
#include <string_view>
#include <vector>

#include "text/Suggestions.hpp"

namespace slungsim {

/// True if `text` is well-formed UTF-8 (no overlongs, no surrogates, <= U+10FFFF).
bool isValidUtf8(std::string_view text);
/// Offset of the first byte that does not start a valid UTF-8 sequence, or npos.
std::size_t firstInvalidUtf8(std::string_view text);
/// Offset of the first control character YAML does not allow (C0 other than tab, LF, CR), or
/// npos. worlds/YamlText.hpp checks every YAML text with it (yaml-cpp 0.7 hangs on a NUL byte).
std::size_t firstControlCharacter(std::string_view text);
/// `text` with every byte that is not printable ASCII or part of valid UTF-8 written as \xHH,
/// so a message that echoes user input stays valid UTF-8 itself.
std::string printable(std::string_view text);

}  // namespace slungsim
