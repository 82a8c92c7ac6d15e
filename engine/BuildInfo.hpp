#pragma once
// What built this binary, for provenance in every summary.json: a result table without the
// exact code behind each row is not a result.

namespace slungsim {

const char* slungsimVersion();  ///< the project version (CMake's PROJECT_VERSION)
const char* gitRevision();      ///< short hash at build time, "-dirty" if modified, or "unknown"
const char* buildType();        ///< CMAKE_BUILD_TYPE
const char* compilerId();       ///< e.g. "GNU 12.2.0"
int bulletVersion();            ///< Bullet's btGetVersion(), e.g. 324 for 3.24

}  // namespace slungsim
