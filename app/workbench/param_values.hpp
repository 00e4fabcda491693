#pragma once
#include <map>
#include <string>

#include "common/parameters.hpp"

namespace gw::app {

/// Parameter values by name: an edit's before or after, and what the GUI thread sends the
/// engine's thread (typed; parsed from JSON only when read from a file).
using ParamValues = std::map<std::string, ParamValue>;

}  // namespace gw::app
