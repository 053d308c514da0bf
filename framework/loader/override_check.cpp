#include "framework/loader/override_check.h"

#include <algorithm>
#include <cctype>

#include "framework/loader/recipe.h"
#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/text.h"

namespace blocksim {
namespace {

// The parameters named exactly as full's last part inside the subsystem full names
// (anywhere, for a name without a path), so that "s1/b" finds "s1/motor/b" one level
// down before "s1/J", a typo away.
std::vector<std::string> same_name_below(const std::vector<std::string>& paths, const std::string& full) {
  const auto slash = full.rfind('/');
  const std::string prefix = slash == std::string::npos ? "" : full.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? full : full.substr(slash + 1);
  std::vector<std::string> found;
  for (const auto& p : paths) {
    if (p == full || p.compare(0, prefix.size(), prefix) != 0) continue;
    const auto leaf = p.rfind('/');
    if ((leaf == std::string::npos ? p : p.substr(leaf + 1)) == name) found.push_back(p);
  }
  return found;
}

bool equal_but_for_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
           return std::tolower(x) == std::tolower(y);
         });
}

// The nearest names: the same name but for case first ("k" for "K"), then the same
// name further down (same_name_below), then near_names' typos.
std::string did_you_mean(const DiagramRecipe& recipe, const std::string& full) {
  const std::vector<std::string> paths = parameter_paths(recipe);
  std::vector<std::string> near = near_names(full, paths);
  const bool case_only = !near.empty() && equal_but_for_case(near.front(), full);
  if (!case_only) {
    std::vector<std::string> below = same_name_below(paths, full);
    if (!below.empty()) near = std::move(below);
  }
  if (near.size() > 5) near.resize(5);
  return near.empty() ? "" : "; did you mean " + quoted_list(near) + "?";
}

}  // namespace

std::vector<std::string> parameter_paths(const DiagramRecipe& recipe) {
  std::vector<std::string> out;
  for (const auto& s : recipe.scopes)
    for (const auto& e : s.entries) out.push_back(s.path.empty() ? e.name : s.path + "/" + e.name);
  return out;
}

std::string unknown_parameter(const DiagramRecipe& recipe, const std::string& full) {
  const auto slash = full.rfind('/');
  const std::string path = slash == std::string::npos ? "" : full.substr(0, slash);
  const std::string name = slash == std::string::npos ? full : full.substr(slash + 1);
  const DiagramRecipe::Scope* scope = nullptr;
  std::vector<std::string> instances;
  for (const auto& s : recipe.scopes) {
    if (s.path == path) scope = &s;
    if (!s.path.empty()) instances.push_back(s.path);
  }
  if (!scope)
    return "no subsystem instance '" + path + "'" + did_you_mean(recipe, full) +
           " (instances: " + join_or(instances, "none") + ")";
  std::vector<std::string> names;
  for (const auto& e : scope->entries) {
    if (e.name == name) return "";
    names.push_back(e.name);
  }
  std::string have = "parameters: " + join_or(names, "none");
  // At the top, say where the others are: PATH/NAME reaches a subsystem's.
  if (path.empty() && !instances.empty()) have += "; subsystem instances, for PATH/NAME: " + join_or(instances, "none");
  return scope->label + " has no parameter '" + name + "'" + did_you_mean(recipe, full) + " (" + have + ")";
}

void check_overrides(const DiagramRecipe& recipe, const std::string& file,
                     const std::vector<std::pair<std::string, std::string>>& overrides,
                     const std::string& origin, const std::map<std::string, SourceLocation>& locations) {
  for (const auto& [full, value] : overrides) {
    std::string why = unknown_parameter(recipe, full);
    if (why.empty()) continue;
    if (auto at = locations.find(full); at != locations.end())
      throw InputError(at->second, "parameter file: " + full + ": " + why);
    throw InputError({file, 0}, origin + " " + full + ": " + why);
  }
}

}  // namespace blocksim
