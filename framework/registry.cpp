#include "framework/registry.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "framework/error.h"

namespace blocksim {

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::add(BlockType type) {
  std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("block type '" + name + "' registered twice");
}

const BlockType* Registry::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

namespace {
// Edits (insert, delete, substitute, swap two neighbours) turning a into b.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// Case-insensitive equality, a common prefix of 3+ letters, or a typo or two
// ("Gian" for Gain): enough to suggest a fix.
bool looks_like(const std::string& a, const std::string& b) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    return s;
  };
  std::string la = lower(a), lb = lower(b);
  if (la == lb) return true;
  size_t n = 0;
  while (n < la.size() && n < lb.size() && la[n] == lb[n]) ++n;
  return n >= 3 || edit_distance(la, lb) <= (std::min(la.size(), lb.size()) < 6 ? 1u : 2u);
}
}  // namespace

const BlockType& Registry::get(const std::string& name) const {
  if (const BlockType* t = find(name)) return *t;
  std::string near;
  for (const auto& [n, t] : types_)
    if (looks_like(name, n)) near += (near.empty() ? "" : ", ") + n;
  std::string msg = "unknown block type '" + name + "'";
  msg += near.empty() ? " (`blocksim blocks` lists them)" : " (did you mean " + near + "?)";
  throw InputError(msg);
}

std::vector<const BlockType*> Registry::all() const {
  std::vector<const BlockType*> v;
  for (const auto& [n, t] : types_) v.push_back(&t);
  std::sort(v.begin(), v.end(), [](auto* a, auto* b) {
    return a->library != b->library ? a->library < b->library : a->name < b->name;
  });
  return v;
}

}  // namespace blocksim
