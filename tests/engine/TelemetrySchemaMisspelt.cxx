// Not part of a test binary: ctest compiles this file twice (tests/CMakeLists.txt), once with
// SLUNGSIM_COLUMN "pitch", which must compile, and once with "pich", which must not: a column
// name looked up through telemetryColumnName() is checked at compile time.
#include "engine/TelemetrySchema.hpp"

constexpr std::string_view kName = slungsim::telemetryColumnName(SLUNGSIM_COLUMN);
static_assert(!kName.empty());
