// A block library for the plugin tests: one block y = K*u, registered under
// TEST_BLOCK_NAME so the same source gives the good, the twin and the wrong-tag library.
#include "framework/block.h"
#include "framework/registry.h"

#ifndef TEST_BLOCK_NAME
#define TEST_BLOCK_NAME "ScaleBy"
#endif

namespace plugin_test {

class ScaleBy : public blocksim::Block {
 public:
  static void declare_params(blocksim::ParamSchema& s) { s.scalar("K", "-", "1", "factor"); }
  explicit ScaleBy(const blocksim::Params& p) : k_(p.scalar("K")) {
    u_ = declare_input("u", 1);
    y_ = declare_output("y", 1, blocksim::Depends::on({u_}));
  }
  void outputs(const blocksim::Context& c) const override { c.out(y_) = k_ * c.in(u_); }

 private:
  double k_;
  blocksim::InputPort u_;
  blocksim::OutputPort y_;
};

}  // namespace plugin_test

BLOCKSIM_REGISTER_BLOCK(plugin_test::ScaleBy, TEST_BLOCK_NAME, "test_plugins", "y = K*u (plugin test)")
