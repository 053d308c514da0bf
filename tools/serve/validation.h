// The loader's own verdict on a diagram's text, as the editor shows it: the text is
// loaded (and compiled, which checks wires and widths) exactly as `blocksim check`
// would load the file, and the error, in the loader's words, is mapped to the
// element of the text it names, so the editor can show it at the block.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace blocksim::serve {

// {"ok": true} or {"ok": false, "errors": [{"message": "FILE:LINE: error: ...",
// "line", "file" (as the loader named it), "element" (block, subsystem, param,
// connect... at that line, when it is in this text), "name" (its name attribute),
// "define" (the subsystem type that element lies in), "param" (the parameter or
// <simulation> setting the message names, if any)}]}. `file` anchors includes;
// `file_texts` stand in for included files (LoadOptions::file_texts).
nlohmann::json validate_text(const std::string& xml, const std::filesystem::path& file,
                             const std::map<std::string, std::string>& file_texts = {});

}  // namespace blocksim::serve
