// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "gl_program.h"

#include <cstddef>
#include <stdexcept>

namespace loopbench::render::detail {
namespace {

[[noreturn]] void Fail(const std::string& who, const std::string& what) {
  throw std::runtime_error(who + " (OSMesa/llvmpipe): " + what);
}

GLuint Compile(GLenum type, const char* source, const std::string& who) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    Fail(who, std::string("shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

OSMesaContext CreateCoreContext(GLenum format) {
  const int attributes[] = {OSMESA_FORMAT,
                            static_cast<int>(format),
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

GLuint BuildProgram(const char* vertex_source, const char* fragment_source,
                    const std::string& who) {
  const GLuint vertex = Compile(GL_VERTEX_SHADER, vertex_source, who);
  const GLuint fragment = Compile(GL_FRAGMENT_SHADER, fragment_source, who);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked == 0) Fail(who, "shader program does not link");
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  return program;
}

VertexBuffer MakeVertexBuffer(VertexAttributes attributes) {
  VertexBuffer buffer;
  glGenVertexArrays(1, &buffer.vao);
  glGenBuffers(1, &buffer.vbo);
  glBindVertexArray(buffer.vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(0));
  if (attributes == VertexAttributes::kAll) {
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, nx)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, r)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_UNSIGNED_BYTE, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, semantic)));
  }
  glBindVertexArray(0);
  return buffer;
}

void Upload(const VertexBuffer& buffer, const std::vector<Vertex>& vertices, GLenum usage) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), usage);
}

}  // namespace loopbench::render::detail
