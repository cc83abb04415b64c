// The user's program in our pipeline: built, checked against its interface, fed its uniforms.
#pragma once

#include "raster/gl_object.h"
#include "raster/user_program.h"
#include "scenes/scene.h"

namespace shadecheck::raster {

// Compiles and links the program, fragment output `fragColor` at location 0. Throws
// UserShaderError with the driver's messages at the user's file:line, or naming a
// uniform whose type differs from the interface's.
GlObject buildUserProgram(const UserProgram& program);

// The interface's per-scene uniforms: projection and the lights, in eye space, in the
// order both engines sum them (scenes/light_order.h). fillUnusedSlots is the
// differential probe: hw2's slots past numused get a nonzero light instead of zeros.
void setSceneUniforms(unsigned int program, const UserProgram& user, const scenes::Scene& scene,
                      bool fillUnusedSlots);

// The interface's per-object uniforms: modelview (and normalmatrix) and the material.
void setObjectUniforms(unsigned int program, const UserProgram& user, const scenes::Camera& camera,
                       const scenes::Object& object);

}  // namespace shadecheck::raster
