// The one place raster/ includes OpenGL: OSMesa's headers with the GL 3.3+ prototypes.
#pragma once

// The entry points are linked directly from libOSMesa (PLATFORM_FACTS: linking the
// system libGL as well turns every gl* call into a silent no-op), so the prototypes
// are declared rather than loaded through OSMesaGetProcAddress.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/glext.h>
