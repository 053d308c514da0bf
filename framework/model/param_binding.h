// Turns the parameter texts given to a block (XML attributes, test maps) into the
// checked values its constructor reads, using the block type's schema.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "framework/expression.h"
#include "framework/param.h"

namespace blocksim {

// Throws ParamError(name, why) for an unknown, missing, malformed, non-finite or
// rejected parameter. Numeric texts are expressions resolved through `lookup`.
Params bind_params(const ParamSchema& schema, const std::map<std::string, std::string>& given,
                   const NameLookup& lookup);

// The names TEXT, as the value of SPEC, takes from the parameters in scope: every
// name of a numeric expression, the names of an expression Text that are not its
// block's own, none for other kinds. Throws ParamError on a syntax error.
std::vector<std::string> scope_names(const ParamSpec& spec, const std::string& text);

// "; parameter 'signs' sets how many inputs there are" for a block type whose
// schema has a parameter that sets the count of `ports` ("inputs" or "outputs",
// ParamSchema::sets_port_count); "" for another type or one not registered.
std::string port_count_note(const std::string& block_type, const std::string& ports);

// Parses one value of the given kind (used for defaults and overrides too).
ParamValue parse_param_value(const ParamSpec& spec, const std::string& text,
                             const NameLookup& lookup);

}  // namespace blocksim
