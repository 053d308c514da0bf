#include "tools/serve/palette.h"

#include "framework/registry.h"
#include "tools/serve/block_ports.h"

namespace blocksim::serve {

nlohmann::json palette_json() {
  nlohmann::json types = nlohmann::json::array();
  for (const BlockType* type : Registry::instance().all()) {
    nlohmann::json params = nlohmann::json::array();
    for (const auto& spec : type->schema.specs())
      params.push_back({{"name", spec.name},
                        {"kind", to_string(spec.kind)},
                        {"unit", spec.unit},
                        {"default", spec.default_text ? nlohmann::json(*spec.default_text) : nlohmann::json(nullptr)},
                        {"doc", spec.doc}});
    types.push_back({{"type", type->name},
                     {"library", type->library},
                     {"doc", type->doc},
                     {"ports", block_ports(type->name, {})},
                     {"params", params}});
  }
  return types;
}

}  // namespace blocksim::serve
