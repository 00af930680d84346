// The OpenGL context the rendering subcommands (lumo render, lumo demo) draw in: headless EGL
// with a KHR_debug log that records every message, so that any GL error becomes a lumo::Error.
#pragma once

#include "lumo/gl/Context.h"

namespace lumo::app {

// Throws lumo::Error naming what is missing when headless OpenGL 4.5 is not available here.
gl::Context createRenderContext();

// Throws lumo::Error listing the GL errors recorded so far, if any.
void throwOnGlErrors(gl::Context& context);

}  // namespace lumo::app
