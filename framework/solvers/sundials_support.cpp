#include "framework/solvers/sundials_support.h"

#include <sstream>

#include "framework/error.h"

namespace blocksim::sundials_support {

void check(int flag, const char* call, double t, char* (*flag_name)(long), const std::string& detail) {
  if (flag >= 0) return;
  std::ostringstream s;
  s << call << " failed at t = " << t << ": ";
  if (flag_name) {
    char* name = flag_name(flag);
    s << name;
    free(name);  // SUNDIALS allocates the name with malloc
  } else {
    s << "flag " << flag;
  }
  if (!detail.empty()) s << " (" << detail << ")";
  throw SolverError(t, s.str());
}

void check_created(const void* object, const char* call) {
  if (!object) throw SolverError(0, std::string(call) + " returned no object (out of memory?)");
}

}  // namespace blocksim::sundials_support
