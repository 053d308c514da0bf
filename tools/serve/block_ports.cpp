#include "tools/serve/block_ports.h"

#include "framework/model/param_binding.h"

namespace blocksim::serve {

namespace {
nlohmann::json ports_json(const Block& block) {
  nlohmann::json inputs = nlohmann::json::array(), outputs = nlohmann::json::array();
  for (const auto& in : block.inputs()) inputs.push_back({{"name", in.name}, {"unit", in.unit}});
  for (const auto& out : block.outputs_decl()) outputs.push_back({{"name", out.name}, {"unit", out.unit}});
  return {{"inputs", inputs}, {"outputs", outputs}};
}

// A stand-in for each required parameter the texts leave out, by kind.
std::map<std::string, std::string> with_stand_ins(const ParamSchema& schema, std::map<std::string, std::string> texts) {
  for (const auto& spec : schema.specs())
    if (!spec.default_text && !texts.count(spec.name)) texts[spec.name] = spec.kind == ParamKind::Text ? "u" : "1";
  return texts;
}

std::unique_ptr<Block> try_build(const BlockType& type, const std::map<std::string, std::string>& texts) {
  try {
    const NameLookup any_name_is_one = [](const std::string&) -> std::optional<double> { return 1.0; };
    return type.create(bind_params(type.schema, with_stand_ins(type.schema, texts), any_name_is_one));
  } catch (const std::exception&) {
    return nullptr;
  }
}
}  // namespace

std::unique_ptr<Block> example_block(const BlockType& type, const std::map<std::string, std::string>& given) {
  auto block = given.empty() ? nullptr : try_build(type, given);
  return block ? std::move(block) : try_build(type, {});
}

nlohmann::json block_ports(const std::string& type_name, const std::map<std::string, std::string>& given) {
  const BlockType* type = Registry::instance().find(type_name);
  if (!type) return nullptr;
  std::map<std::string, std::string> known;  // only the block's own parameters (not x, y)
  for (const auto& [name, text] : given)
    if (const ParamSpec* spec = type->schema.find(name); spec && !spec->file_path) known[name] = text;
  auto block = example_block(*type, known);
  return block ? ports_json(*block) : nlohmann::json(nullptr);
}

}  // namespace blocksim::serve
