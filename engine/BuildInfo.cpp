#include "engine/BuildInfo.hpp"

namespace slungsim {

const char* slungsimVersion() {
  return SLUNGSIM_VERSION;
}
const char* buildType() {
  return SLUNGSIM_BUILD_TYPE;
}
const char* compilerId() {
  return SLUNGSIM_COMPILER;
}

}  // namespace slungsim
