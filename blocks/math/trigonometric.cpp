#include "blocks/math/trigonometric.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Trigonometric::declare_params(ParamSchema& s) {
  s.text("function", "sin", "one of: " + function_choices(trigonometric_functions()));
}

Trigonometric::Trigonometric(const Params& p)
    : ElementwiseFunction(find_function(trigonometric_functions(), p.text("function"), "function")) {}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Trigonometric, "Trigonometric", "math",
                        "y = sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, asinh, acosh or atanh of u")
