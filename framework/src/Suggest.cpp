#include "junction/framework/Suggest.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace junction
{
    namespace
    {
        bool sameLetter(char x, char y)
        {
            return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
        }

        /** Optimal string alignment: insertions, deletions, substitutions and swaps of neighbours
            ("slove" for "solve") each cost one; case is ignored. */
        std::size_t editDistance(const std::string &a, const std::string &b)
        {
            std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
            for (std::size_t i = 0; i <= a.size(); ++i)
                d[i][0] = i;
            for (std::size_t j = 0; j <= b.size(); ++j)
                d[0][j] = j;
            for (std::size_t i = 1; i <= a.size(); ++i)
                for (std::size_t j = 1; j <= b.size(); ++j)
                {
                    d[i][j] = std::min(
                        {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (sameLetter(a[i - 1], b[j - 1]) ? 0 : 1)});
                    if (i > 1 && j > 1 && sameLetter(a[i - 1], b[j - 2]) && sameLetter(a[i - 2], b[j - 1]))
                        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
                }
            return d[a.size()][b.size()];
        }
    } // namespace

    std::string closestMatch(const std::string &word, const std::vector<std::string> &candidates)
    {
        std::string best;
        std::size_t bestDistance = 0;
        for (const auto &c : candidates)
        {
            const std::size_t d = editDistance(word, c);
            const std::size_t limit = std::max<std::size_t>(1, std::max(word.size(), c.size()) / 3);
            // A word all of whose letters differ ("G" for "F") is no typo.
            if (d <= limit && d < std::max(word.size(), c.size()) && (best.empty() || d < bestDistance))
            {
                best = c;
                bestDistance = d;
            }
        }
        return best;
    }

    std::string didYouMean(const std::string &word, const std::vector<std::string> &candidates)
    {
        const std::string match = closestMatch(word, candidates);
        return match.empty() ? std::string() : "; did you mean '" + match + "'?";
    }
} // namespace junction
