#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gc {

// The candidate closest to `word` by edit distance, if it is close enough to
// be a likely typo (for "did you mean ...?").
std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace gc
