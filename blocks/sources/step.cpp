#include "blocks/sources/step.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Step::declare_params(ParamSchema& s) {
  s.scalar("time", "s", "0", "time of the step")
      .scalar("initial", "-", "0", "output before the step")
      .scalar("final", "-", "1", "output from the step on");
}

Step::Step(const Params& p)
    : time_(p.scalar("time")), initial_(p.scalar("initial")), final_(p.scalar("final")) {
  y_ = declare_output("y", 1, Depends::none());
}

void Step::outputs(const Context& c) const { c.out(y_) = c.time() < time_ ? initial_ : final_; }

void Step::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  if (time_ >= t0 && time_ <= t_end) times.push_back(time_);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Step, "Step", "sources",
                        "y = initial before `time`, final from then on")
