#include "framework/registry.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/text.h"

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

const BlockType& Registry::get(const std::string& name) const {
  if (const BlockType* t = find(name)) return *t;
  std::vector<std::string> names;
  for (const auto& [n, t] : types_) names.push_back(n);
  std::string near = join(near_names(name, names));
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
