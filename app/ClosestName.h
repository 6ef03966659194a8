#pragma once
// Spelling help for the command line: which of a few known names a mistyped word was most
// likely meant to be. Pure function, no state.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace coalesce::app {

// The candidate with the fewest single-character edits (insertions, deletions,
// substitutions, swaps of neighbours) from `word`, if that is at most `maxEdits`; the first
// such candidate on a tie.
std::optional<std::string> closestName(std::string_view word,
                                       std::span<const std::string_view> candidates,
                                       std::size_t maxEdits = 2);

} // namespace coalesce::app
