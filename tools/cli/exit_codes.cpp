#include "tools/cli/exit_codes.h"

#include <filesystem>
#include <iostream>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "tools/cli/interrupts.h"

namespace blocksim::cli {

int run_reporting_errors(const std::function<int()>& action) {
  try {
    return action();
  } catch (const Interrupted& e) {  // a stop request: what was finished is kept by whoever threw
    std::cerr << "blocksim: " << e.what() << " (" << signal_name(e.signal()) << ")\n";
    return interrupted_exit_code(e.signal());
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const SolverError& e) {
    std::cerr << "error: solver failed: " << e.what() << "\n";
    return kExitSolverFailure;
  } catch (const IoError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitIoFailure;
  } catch (const std::filesystem::filesystem_error& e) {  // creating a folder, renaming
    std::cerr << "error: " << e.what() << "\n";
    return kExitIoFailure;
  } catch (const std::exception& e) {  // a value the engine rejected (std::invalid_argument, ...)
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace blocksim::cli
