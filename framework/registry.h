// The registry of block types by name: factory, parameter schema and doc. The XML
// loader, `blocksim blocks` and the generated docs all read it. Built-in blocks
// register from static initialisers; a block library loaded at run time hands its
// types over once its ABI tag has been checked (framework/plugin.h).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/block.h"
#include "framework/param.h"

namespace blocksim {

struct BlockType {
  std::string name;
  std::string library;  // "sources", "math", ..., "pneumatic"
  std::string doc;      // one sentence
  ParamSchema schema;
  std::function<std::unique_ptr<Block>(const Params&)> create;
  std::string source;   // the block library file it was loaded from; "" when built in
};

// Where a block library's types go once blocksim has accepted the library.
class BlockTypeSink {
 public:
  virtual ~BlockTypeSink() = default;
  virtual void add(BlockType type) = 0;
};

class Registry {
 public:
  static Registry& instance();

  void add(BlockType type);
  const BlockType* find(const std::string& name) const;
  const BlockType& get(const std::string& name) const;  // throws InputError naming near matches
  std::vector<const BlockType*> all() const;              // sorted by library, then name

 private:
  std::map<std::string, BlockType> types_;
};

namespace detail {
#ifdef BLOCKSIM_PLUGIN
// In a block library (blocksim_add_block_library): the library's own list, handed over by
// blocksim_plugin_register. Unnamed namespace: blocksim's own Registrar never interposes.
__attribute__((visibility("hidden"))) std::vector<BlockType>& plugin_pending_types();
namespace {
struct Registrar { explicit Registrar(BlockType type) { plugin_pending_types().push_back(std::move(type)); } };
}  // namespace
#else
struct Registrar {
  explicit Registrar(BlockType type) { Registry::instance().add(std::move(type)); }
};
#endif
template <class B>
BlockType make_block_type(std::string name, std::string library, std::string doc) {
  BlockType t;
  t.name = std::move(name);
  t.library = std::move(library);
  t.doc = std::move(doc);
  B::declare_params(t.schema);
  t.create = [](const Params& p) -> std::unique_ptr<Block> { return std::make_unique<B>(p); };
  return t;
}
}  // namespace detail

}  // namespace blocksim

#define BLOCKSIM_CONCAT_INNER(a, b) a##b
#define BLOCKSIM_CONCAT(a, b) BLOCKSIM_CONCAT_INNER(a, b)

// One line per block type, in its .cpp: BLOCKSIM_REGISTER_BLOCK(Gain, "Gain", "math", "y = K*u")
#define BLOCKSIM_REGISTER_BLOCK(Class, Name, Library, Doc)                          \
  namespace {                                                                       \
  const ::blocksim::detail::Registrar BLOCKSIM_CONCAT(registrar_, __LINE__){        \
      ::blocksim::detail::make_block_type<Class>(Name, Library, Doc)};              \
  }
