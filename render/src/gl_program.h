// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The OSMesa context and shader-program set-up shared by the camera and visibility renderers.
#pragma once

#include <string>

#include "gl_headers.h"

namespace loopbench::render::detail {

/// An OpenGL 3.3 core context whose default framebuffer has `format` (OSMESA_BGRA, OSMESA_RGBA)
/// and no depth, stencil or accumulation buffers (the renderers draw into their own
/// framebuffers); nullptr when Mesa cannot make one.
OSMesaContext CreateCoreContext(GLenum format);

/// Compiles and links a vertex and a fragment shader into a program (in the current context).
/// @throws std::runtime_error "<who> (OSMesa/llvmpipe): ..." with the compiler's log.
GLuint BuildProgram(const char* vertex_source, const char* fragment_source, const std::string& who);

}  // namespace loopbench::render::detail
