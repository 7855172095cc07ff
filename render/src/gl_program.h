// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The OSMesa context and shader-program set-up shared by the camera and visibility renderers.
#pragma once

#include <string>
#include <vector>

#include "gl_headers.h"
#include "scene_geometry.h"

namespace loopbench::render::detail {

/// An OpenGL 3.3 core context whose default framebuffer has `format` (OSMESA_BGRA, OSMESA_RGBA)
/// and no depth, stencil or accumulation buffers (the renderers draw into their own
/// framebuffers); nullptr when Mesa cannot make one.
OSMesaContext CreateCoreContext(GLenum format);

/// Compiles and links a vertex and a fragment shader into a program (in the current context).
/// @throws std::runtime_error "<who> (OSMesa/llvmpipe): ..." with the compiler's log.
GLuint BuildProgram(const char* vertex_source, const char* fragment_source, const std::string& who);

/// Which attributes of detail::Vertex a program reads: location 0 position, and with kAll also
/// 1 normal, 2 colour (normalised bytes, shading in alpha), 3 semantic id (byte as float).
enum class VertexAttributes { kPositions, kAll };

/// A vertex array object with one buffer of detail::Vertex bound to it.
struct VertexBuffer {
  GLuint vao{0};
  GLuint vbo{0};
};

/// Makes a vertex array and buffer reading `attributes` (in the current context).
VertexBuffer MakeVertexBuffer(VertexAttributes attributes);

/// Replaces the buffer's contents (GL_STATIC_DRAW for the town, GL_STREAM_DRAW per frame).
void Upload(const VertexBuffer& buffer, const std::vector<Vertex>& vertices, GLenum usage);

}  // namespace loopbench::render::detail
