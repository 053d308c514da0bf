// Runs backlash_demo.xml through the embedding API and checks what the model says:
// after the first reversal the driven side swings between -(1 - w/2) and 1 - w/2.
//   run_backlash DIAGRAM [width]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "framework/embed/blocksim.h"

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::cerr << "usage: run_backlash DIAGRAM [width]\n";
    return 2;
  }
  const double width = argc > 2 ? std::stod(argv[2]) : 0.4;
  auto sim = blocksim::embed::Simulation::from_file(argv[1]);
  sim.set("width", width);
  const blocksim::embed::Result result = sim.run();
  if (result.failure()) {
    std::cerr << "solver failed at t = " << result.failure()->time << ": " << result.failure()->message << "\n";
    return 3;
  }
  const auto& t = result.column("time");
  const auto& y = result.column("y");
  double high = -1e300, low = 1e300;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 1.0) high = std::max(high, y[i]), low = std::min(low, y[i]);
  const double expected = 1 - width / 2;
  std::cout << "width " << width << ": y swings in [" << low << ", " << high << "], expected +-" << expected << "; "
            << result.statistic("crossings") << " contact changes, " << result.statistic("steps") << " steps\n";
  return std::abs(high - expected) < 1e-3 && std::abs(low + expected) < 1e-3 ? 0 : 1;
} catch (const blocksim::InputError& e) {
  std::cerr << e.what() << "\n";
  return 2;
}
