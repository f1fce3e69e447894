// A core file (src/model) that includes a header of the fixed part: the
// architecture check must reject it (tests/architecture/ExpectForbidden.cmake).
#include "rheo/model.hpp"
#include "rheo/fixed/engine.hpp"
