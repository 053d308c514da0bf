#include "blocks/sinks/terminator.h"

#include "framework/registry.h"

namespace blocksim::blocks {

Terminator::Terminator(const Params&) { declare_input("u", Width::inherited()); }

void Terminator::outputs(const Context&) const {}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Terminator, "Terminator", "sinks",
                        "ends an unused signal")
