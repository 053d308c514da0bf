// "Did you mean ...?" for a name the user got wrong: the candidates that look like
// it, for block types, parameters and --set paths alike.
#pragma once

#include <string>
#include <vector>

namespace blocksim {

// The candidates that look like `name`: equal but for case, a common prefix of 3+
// letters, or a typo or two ("Gian" for "Gain"). A path ("plant/ML") is also
// compared by its last part, so "ML" finds "plant/ML". Only the closest ones (as
// close as the best), at most `most`.
std::vector<std::string> near_names(const std::string& name, const std::vector<std::string>& candidates,
                                    size_t most = 5);

// "'a', 'b'" from {"a", "b"}.
std::string quoted_list(const std::vector<std::string>& names);

}  // namespace blocksim
