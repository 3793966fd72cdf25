#pragma once
// "did you mean ...?" for every message about an unknown name (options, subcommands, file keys,
// scenario names): one edit-distance rule for all.

#include <string>
#include <vector>

namespace junction
{
    /** The candidate closest to `word` by edit distance when it is close enough to be a likely typo
        (at most a third of the longer word, at least 1; a case-only difference counts as close);
        empty when none is. Ties go to the first candidate. */
    std::string closestMatch(const std::string &word, const std::vector<std::string> &candidates);

    /** "; did you mean 'x'?" for the closest match, or "" when there is none. */
    std::string didYouMean(const std::string &word, const std::vector<std::string> &candidates);
} // namespace junction
