// How deep a diagram may nest, and why: each level is a recursion of the loader (or
// of the parameter evaluation, through muparser's callbacks), and the stack of a
// thread is 8 MB. The limits are far beyond any drawn diagram and keep the stack use
// below 1 MB even with AddressSanitizer's larger frames (docs/reliability.md).
#pragma once

namespace blocksim::limits {

inline constexpr int kMaxParameterDepth = 100;  // a parameter defined by one defined by one ...
inline constexpr int kMaxSubsystemDepth = 100;  // subsystems inside subsystems
inline constexpr int kMaxIncludeDepth = 50;     // a file including one including one ...

}  // namespace blocksim::limits
