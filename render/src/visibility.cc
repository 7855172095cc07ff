// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/render/visibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "loopbench/common/error.h"

#include "camera_view.h"
#include "gl_headers.h"
#include "gl_program.h"
#include "scene_geometry.h"

namespace loopbench::render {
namespace {

using detail::CameraView;
using detail::InView;

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * vec4(a_position, 1.0); }
)";

// The instance id in red (low byte) and green (high byte); 0 is "not an actor of interest".
constexpr const char* kFragmentShader = R"(#version 330 core
uniform vec2 u_id;
out vec4 frag;
void main() { frag = vec4(u_id / 255.0, 0.0, 1.0); }
)";

[[noreturn]] void GlFailure(const std::string& what) {
  throw std::runtime_error("visibility renderer (OSMesa/llvmpipe): " + what);
}

}  // namespace

struct VisibilityRenderer::Impl {
  CameraRendererOptions options;
  OSMesaContext context{nullptr};
  std::vector<std::uint8_t> default_buffer = std::vector<std::uint8_t>(4 * 16 * 16);
  GLuint program{0};
  GLint u_view_projection{-1}, u_id{-1};
  detail::VertexBuffer static_buffer, dynamic_buffer;
  GLuint framebuffer{0}, colour_buffer{0}, depth_buffer{0};
  int fb_width{0}, fb_height{0};
  detail::StaticScene scene;
  detail::DynamicScene actors;  // objects[i] is snapshot.actors[i]
  detail::DynamicScene others;  // props and traffic lights: occluders only
  std::vector<GLint> firsts;
  std::vector<GLsizei> counts;
  std::vector<std::uint8_t> pixels;

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 16, 16) == GL_FALSE) {
      GlFailure("OSMesaMakeCurrent failed");
    }
  }

  void EnsureFramebuffer(int width, int height) {
    if (width <= fb_width && height <= fb_height) return;
    fb_width = std::max(width, fb_width);
    fb_height = std::max(height, fb_height);
    if (framebuffer == 0) glGenFramebuffers(1, &framebuffer);
    if (colour_buffer == 0) glGenRenderbuffers(1, &colour_buffer);
    if (depth_buffer == 0) glGenRenderbuffers(1, &depth_buffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, fb_width, fb_height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, fb_width, fb_height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      GlFailure("the instance framebuffer is incomplete");
    }
  }

  void SetId(std::uint32_t id) {
    glUniform2f(u_id, static_cast<float>(id & 0xffu), static_cast<float>((id >> 8) & 0xffu));
  }

  void DrawRanges(const CameraView& view, const std::vector<detail::DrawRange>& ranges,
                  double max_distance) {
    firsts.clear();
    counts.clear();
    for (const detail::DrawRange& range : ranges) {
      if (!InView(view, range.bounds, max_distance)) continue;
      firsts.push_back(static_cast<GLint>(range.first));
      counts.push_back(static_cast<GLsizei>(range.count));
    }
    if (firsts.empty()) return;
    glMultiDrawArrays(GL_TRIANGLES, firsts.data(), counts.data(),
                      static_cast<GLsizei>(firsts.size()));
  }

  void DrawActor(std::size_t index) {
    const detail::DrawRange& range = actors.objects[index];
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(range.first), static_cast<GLsizei>(range.count));
  }

  // Pixels per instance id (1-based index into `slots`) of the image now in the framebuffer.
  void Count(const CameraSpec& camera, std::vector<std::int64_t>& per_id) {
    const std::size_t n =
        static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
    pixels.resize(4 * n);
    glReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    std::fill(per_id.begin(), per_id.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t id = pixels[4 * i] | (static_cast<std::size_t>(pixels[4 * i + 1]) << 8);
      if (id > 0 && id < per_id.size()) ++per_id[id];
    }
  }
};

VisibilityRenderer::VisibilityRenderer(const routes::RoadNetwork& network,
                                       const CameraRendererOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.context = detail::CreateCoreContext(OSMESA_RGBA);
  if (m.context == nullptr) {
    GlFailure("OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context");
  }
  m.MakeCurrent();
  m.program = detail::BuildProgram(kVertexShader, kFragmentShader, "visibility renderer");
  m.u_view_projection = glGetUniformLocation(m.program, "u_view_projection");
  m.u_id = glGetUniformLocation(m.program, "u_id");

  m.scene = detail::BuildStaticScene(network, options.seed);
  m.static_buffer = detail::MakeVertexBuffer(detail::VertexAttributes::kPositions);
  detail::Upload(m.static_buffer, m.scene.vertices, GL_STATIC_DRAW);
  m.dynamic_buffer = detail::MakeVertexBuffer(detail::VertexAttributes::kPositions);
  if (glGetError() != GL_NO_ERROR) GlFailure("setting up the vertex buffers failed");
}

VisibilityRenderer::~VisibilityRenderer() {
  if (impl_ == nullptr || impl_->context == nullptr) return;
  OSMesaDestroyContext(impl_->context);
}

std::vector<CameraVisibility> VisibilityRenderer::Measure(const SceneSnapshot& snapshot,
                                                          const std::vector<CameraSpec>& rig,
                                                          const std::vector<ActorId>& targets) {
  CheckRig(rig, impl_->options);
  Impl& m = *impl_;
  m.MakeCurrent();
  int width = 0, height = 0;
  for (const CameraSpec& camera : rig) {
    width = std::max(width, camera.width);
    height = std::max(height, camera.height);
  }
  m.EnsureFramebuffer(width, height);

  // Actors alone (one range each, in snapshot order), then props and traffic lights; no rain.
  SceneSnapshot only_actors;
  only_actors.actors = snapshot.actors;
  only_actors.frame = snapshot.frame;
  detail::BuildDynamicScene(only_actors, m.actors);
  LOOPBENCH_DEMAND(m.actors.objects.size() == snapshot.actors.size());
  SceneSnapshot rest;
  rest.stop_lines = snapshot.stop_lines;
  rest.signals = snapshot.signals;
  rest.props = snapshot.props;
  detail::BuildDynamicScene(rest, m.others);
  const std::size_t others_first = m.actors.vertices.size();
  for (detail::DrawRange& range : m.others.objects) range.first += others_first;
  std::vector<detail::Vertex> all = m.actors.vertices;
  all.insert(all.end(), m.others.vertices.begin(), m.others.vertices.end());
  detail::Upload(m.dynamic_buffer, all, GL_STREAM_DRAW);

  // slot k (1-based) is targets' k-th id found in the snapshot.
  std::vector<std::size_t> slot_actor;  // snapshot index per slot - 1
  std::vector<ActorId> slot_id;
  for (const ActorId id : targets) {
    for (std::size_t i = 0; i < snapshot.actors.size(); ++i) {
      if (snapshot.actors[i].id == id) {
        slot_actor.push_back(i);
        slot_id.push_back(id);
        break;
      }
    }
  }
  LOOPBENCH_DEMAND(slot_actor.size() < 0xffffu);
  std::vector<std::int64_t> per_id(slot_actor.size() + 1, 0);

  glBindFramebuffer(GL_FRAMEBUFFER, m.framebuffer);
  glUseProgram(m.program);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

  std::vector<CameraVisibility> result(rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    const CameraSpec& camera = rig[c];
    CameraVisibility& out = result[c];
    out.camera = camera.id;
    out.actors.resize(slot_actor.size());
    const CameraView view = detail::MakeCameraView(snapshot.ego, camera);
    glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE,
                       detail::ColumnMajor(view.view_projection).data());
    glViewport(0, 0, camera.width, camera.height);
    glScissor(0, 0, camera.width, camera.height);

    std::vector<bool> in_view(slot_actor.size(), false);
    bool any = false;
    for (std::size_t k = 0; k < slot_actor.size(); ++k) {
      out.actors[k].id = slot_id[k];
      in_view[k] =
          InView(view, m.actors.objects[slot_actor[k]].bounds, m.options.max_view_distance);
      any = any || in_view[k];
    }
    if (!any) continue;

    // Everything: the town, props, lights and actors in the background id, targets in theirs.
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m.SetId(0);
    glBindVertexArray(m.static_buffer.vao);
    m.DrawRanges(view, m.scene.tiles, m.options.max_view_distance);
    m.DrawRanges(view, m.scene.tile_objects, m.options.max_view_distance);
    m.DrawRanges(view, m.scene.buildings, m.options.max_view_distance);
    m.DrawRanges(view, m.scene.detail_tiles, m.options.detail_distance);
    glBindVertexArray(m.dynamic_buffer.vao);
    m.DrawRanges(view, m.others.objects, m.options.max_view_distance);
    for (std::size_t i = 0; i < snapshot.actors.size(); ++i) {
      const auto slot = std::find(slot_actor.begin(), slot_actor.end(), i);
      if (slot != slot_actor.end()) continue;
      if (InView(view, m.actors.objects[i].bounds, m.options.max_view_distance)) m.DrawActor(i);
    }
    for (std::size_t k = 0; k < slot_actor.size(); ++k) {
      if (!in_view[k]) continue;
      m.SetId(static_cast<std::uint32_t>(k + 1));
      m.DrawActor(slot_actor[k]);
    }
    m.Count(camera, per_id);
    for (std::size_t k = 0; k < slot_actor.size(); ++k) {
      out.actors[k].visible_pixels = per_id[k + 1];
    }
    // Each target alone: its silhouette.
    for (std::size_t k = 0; k < slot_actor.size(); ++k) {
      if (!in_view[k]) continue;
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      m.SetId(static_cast<std::uint32_t>(k + 1));
      m.DrawActor(slot_actor[k]);
      m.Count(camera, per_id);
      ActorVisibility& actor = out.actors[k];
      actor.total_pixels = per_id[k + 1];
      actor.visible_pixels = std::min(actor.visible_pixels, actor.total_pixels);
      if (actor.total_pixels > 0) {
        actor.fraction =
            static_cast<double>(actor.visible_pixels) / static_cast<double>(actor.total_pixels);
      }
    }
  }
  if (glGetError() != GL_NO_ERROR) GlFailure("a GL call failed while rendering");
  return result;
}

}  // namespace loopbench::render
