#include "models/pneumatic/gas.h"

#include <cmath>

namespace blocksim::pneumatic {

GasConstants gas_constants(double k, double R) {
  GasConstants g{k, R, 0, 0, 0};
  g.C1 = std::sqrt(k / R * std::pow(2.0 / (k + 1.0), (k + 1.0) / (k - 1.0)));
  g.C2 = std::sqrt(k / R * 2.0 / (k - 1.0));
  g.Pcr = std::pow(2.0 / (k + 1.0), k / (k - 1.0));
  return g;
}

}  // namespace blocksim::pneumatic
