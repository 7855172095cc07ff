// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "visibility_log.h"

#include <cstdio>
#include <stdexcept>

#include "loopbench/sim/line_of_sight.h"

namespace loopbench::runner {

VisibilityLog::VisibilityLog(const std::filesystem::path& file, const routes::RoadNetwork& network,
                             std::uint64_t town_seed) {
  std::filesystem::create_directories(file.parent_path());
  out_.open(file);
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  out_ << "tick,time_s,camera,actor_id,actor_name,kind,visible_pixels,total_pixels,"
          "pixel_fraction,los_fraction\n";
  render::CameraRendererOptions options;
  options.seed = town_seed;
  renderer_ = std::make_unique<render::VisibilityRenderer>(network, options);
  for (CameraSpec camera : Bench2DriveCameraRig()) {
    camera.width = 400;
    camera.height = 225;
    rig_.push_back(camera);
  }
}

void VisibilityLog::Write(Tick tick, const render::SceneSnapshot& snapshot,
                          const std::vector<std::pair<ActorId, std::string>>& names) {
  std::vector<ActorId> targets;
  for (const ActorView& actor : snapshot.actors) {
    if (!actor.background) targets.push_back(actor.id);
  }
  if (targets.empty()) return;
  const std::vector<render::CameraVisibility> views = renderer_->Measure(snapshot, rig_, targets);
  for (std::size_t c = 0; c < rig_.size(); ++c) {
    const CameraSpec& camera = rig_[c];
    const Vec2 eye = snapshot.ego.pose.ToWorld({camera.x, -camera.y});  // CARLA y is right
    for (const render::ActorVisibility& seen : views[c].actors) {
      const ActorView* target = nullptr;
      std::vector<sim::Footprint> occluders;
      for (const ActorView& actor : snapshot.actors) {
        if (actor.id == seen.id) {
          target = &actor;
        } else {
          occluders.push_back(sim::FootprintOf(actor));
        }
      }
      if (target == nullptr) continue;
      const double los = sim::LineOfSightTo(eye, sim::FootprintOf(*target), occluders).fraction;
      std::string name;
      for (const auto& [id, actor_name] : names) {
        if (id == seen.id) name = actor_name;
      }
      char row[256];
      std::snprintf(row, sizeof row, "%lld,%.2f,%s,%u,%s,%s,%lld,%lld,%.4f,%.4f\n",
                    static_cast<long long>(tick), TickToSeconds(tick), camera.id.c_str(),
                    seen.id.value, name.c_str(), std::string(ToString(target->kind)).c_str(),
                    static_cast<long long>(seen.visible_pixels),
                    static_cast<long long>(seen.total_pixels), seen.fraction, los);
      out_ << row;
    }
  }
  out_.flush();
  if (!out_) throw std::runtime_error("writing the visibility file failed");
}

}  // namespace loopbench::runner
