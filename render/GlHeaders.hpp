#pragma once
// The system GL headers with core prototypes (Mesa's libOSMesa exports the core entry points).
// Included only from render/*.cpp.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
// clang-format off
#include <GL/gl.h>
#include <GL/glext.h>
// clang-format on
