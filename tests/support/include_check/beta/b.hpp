#pragma once
// Fixture of Structure.CoreIncludesCatchesViolation: beta may include alpha.
#include "alpha/a.hpp"
