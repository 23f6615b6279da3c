// nearest_name(): the "did you mean" of every unknown key, plugin or choice.
#include <algorithm>
#include <string>
#include <vector>

#include "saferpath/config_validation.h"

namespace saferpath {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, std::min(word.size(), best.size()) / 3);
  if (best_distance <= limit) return best;
  // An abbreviation ("passthru" for "passthrough") shares a long prefix.
  for (const std::string& c : candidates) {
    std::size_t common = 0;
    while (common < word.size() && common < c.size() && word[common] == c[common]) ++common;
    if (common >= 4 && common * 3 >= word.size() * 2) return c;
  }
  return "";
}

}  // namespace saferpath
