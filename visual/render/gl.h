#pragma once
// The one way the renderer includes OpenGL: the core-profile header with prototypes.
// libOSMesa exports every core entry point the renderer uses, so no loader is needed.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
