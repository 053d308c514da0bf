#include "framework/near_names.h"
#include "framework/text.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <utility>

namespace blocksim {
namespace {

// Suggestions compare names of at most this many letters: a typo of a longer name
// is not a name anyone types, and the work per candidate stays below 128^2 steps
// whatever the input (a 20,000-letter name would otherwise need 3 GB).
constexpr size_t kMaxComparedLength = 128;

// Edits (insert, delete, substitute, swap two neighbours) turning a into b, with the
// three rows of the table the recurrence reads.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return previous[b.size()];
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string leaf(const std::string& s) {
  auto slash = s.rfind('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

// How far apart a and b are when they look alike (0: equal but for case); nullopt
// when they do not.
std::optional<size_t> likeness(const std::string& a, const std::string& b) {
  if (a.size() > kMaxComparedLength || b.size() > kMaxComparedLength) return std::nullopt;
  const std::string la = lower(a), lb = lower(b);
  const size_t d = edit_distance(la, lb);
  size_t prefix = 0;
  while (prefix < la.size() && prefix < lb.size() && la[prefix] == lb[prefix]) ++prefix;
  // A typo changes at most half of a name: "Q" is not a typo of "K".
  const bool typo = d <= (std::min(la.size(), lb.size()) < 6 ? 1u : 2u) && 2 * d <= std::max(la.size(), lb.size());
  if (typo || prefix >= 3) return d;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> near_names(const std::string& name, const std::vector<std::string>& candidates,
                                    size_t most) {
  std::vector<std::pair<size_t, std::string>> near;
  const bool is_path = name.find('/') != std::string::npos;
  for (const auto& c : candidates) {
    std::optional<size_t> whole = likeness(name, c), by_leaf = likeness(leaf(name), leaf(c));
    // A match by the last part alone ranks behind the whole-name ones, and behind
    // those among them that are paths too (or not) as the name is.
    if (whole) near.emplace_back(*whole, c);
    else if (by_leaf) near.emplace_back(*by_leaf + 100 + (is_path != (c.find('/') != std::string::npos) ? 10 : 0), c);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Only the closest: those as close as the best.
  std::vector<std::string> out;
  for (size_t i = 0; i < near.size() && i < most && near[i].first == near[0].first; ++i)
    out.push_back(near[i].second);
  return out;
}

std::string quoted_list(const std::vector<std::string>& names) {
  return join(names, ", ", [](const std::string& n) { return "'" + n + "'"; });
}

}  // namespace blocksim
