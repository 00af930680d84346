#include "RenderContext.h"

#include "lumo/core/Error.h"
#include "lumo/gl/DebugLog.h"

namespace lumo::app {

gl::Context createRenderContext() {
    return gl::Context::createHeadless({.debug = true, .debugPolicy = gl::DebugPolicy::Record});
}

void throwOnGlErrors(gl::Context& context) {
    if (gl::DebugLog* log = context.debugLog(); log && !log->errors().empty())
        throw Error("OpenGL reported errors while rendering:\n" + log->errorReport());
}

}  // namespace lumo::app
