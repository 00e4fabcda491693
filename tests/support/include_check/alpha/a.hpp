#pragma once
// Fixture of Structure.CoreIncludesCatchesViolation: alpha does not depend on beta.
#include "beta/b.hpp"
