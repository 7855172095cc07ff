// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/world.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "contact_detector.h"
#include "sumo_traffic.h"

namespace loopbench::sim {

struct World::Impl {
  explicit Impl(const WorldParams& params)
      : ego(params.ego, params.ego_start, params.ego_start_speed),
        contacts(params.ego_start.position),
        traffic(SumoTrafficParams{params.net_file, params.seed, params.background_vehicles,
                                  params.background_radius, params.ego_start, params.ego.length,
                                  params.ego.width},
                [this] { return ActorId{next_actor_id++}; }) {}

  // Declared first: the traffic's id allocator uses it during construction.
  std::uint32_t next_actor_id{1};
  Tick tick{0};
  EgoModel ego;
  ContactDetector contacts;
  SumoTraffic traffic;
  std::map<ActorId, ActorView> scripted;  // by id
  std::vector<ActorView> actors;          // every actor, sorted by id
  std::vector<ContactEvent> new_contacts;

  void RebuildActors() {
    actors.clear();
    const std::vector<ActorView>& driven = traffic.actors();
    actors.reserve(driven.size() + scripted.size());
    actors.insert(actors.end(), driven.begin(), driven.end());
    for (const auto& [id, view] : scripted) actors.push_back(view);
    std::sort(actors.begin(), actors.end(),
              [](const ActorView& a, const ActorView& b) { return a.id < b.id; });
  }
};

World::World(const WorldParams& params) : impl_(std::make_unique<Impl>(params)) {}

World::~World() = default;

ActorId World::AddScriptedActor(const ScriptedActorSpec& spec) {
  const ActorId id{impl_->next_actor_id++};
  ActorView view;
  view.id = id;
  view.kind = spec.kind;
  view.pose = spec.pose;
  view.length = spec.length;
  view.width = spec.width;
  view.background = false;
  impl_->scripted[id] = view;
  impl_->traffic.AddMirrored(id, spec.kind, spec.pose, spec.length, spec.width);
  impl_->RebuildActors();
  return id;
}

void World::SetActorPose(ActorId id, const Pose2& pose, Vec2 velocity) {
  const auto it = impl_->scripted.find(id);
  if (it == impl_->scripted.end())
    throw std::invalid_argument("SetActorPose: not a scripted actor");
  it->second.pose = pose;
  it->second.velocity = velocity;
}

void World::RemoveActor(ActorId id) {
  impl_->scripted.erase(id);
  impl_->traffic.RemoveMirrored(id);
  impl_->RebuildActors();
}

ActorId World::AddTrafficVehicle(const Pose2& pose, double speed) {
  return impl_->traffic.AddTrafficVehicle(pose, speed);
}

void World::Step(const VehicleControl& control) {
  Impl& impl = *impl_;
  impl.ego.Step(control, kTickSeconds);
  ++impl.tick;

  // Mirror the ego and the scripted actors into SUMO, then let SUMO move its traffic.
  const EgoState& ego = impl.ego.state();
  impl.traffic.SetEgo(ego.pose, ego.forward_speed());
  for (const auto& [id, view] : impl.scripted) {
    impl.traffic.SetMirroredPose(id, view.pose, Dot(view.velocity, view.pose.Forward()));
  }
  impl.traffic.Step();
  impl.RebuildActors();

  // Contacts of the ego with everyone, at the poses of the end of this tick.
  std::vector<Footprint> footprints;
  footprints.reserve(impl.actors.size());
  std::map<ActorId, ActorKind> kinds;
  for (const ActorView& actor : impl.actors) {
    footprints.push_back(Footprint{actor.id, actor.kind, actor.pose, actor.length, actor.width});
    kinds[actor.id] = actor.kind;
  }
  const std::vector<ActorId> begun = impl.contacts.Update(
      Footprint{ActorId{}, ActorKind::kVehicle, ego.pose, ego.length, ego.width}, footprints);
  impl.new_contacts.clear();
  for (const ActorId id : begun) {
    impl.new_contacts.push_back(ContactEvent{impl.tick, id, kinds.at(id), ego.pose.position});
  }
}

Tick World::tick() const { return impl_->tick; }
const EgoState& World::ego() const { return impl_->ego.state(); }
const std::vector<ActorView>& World::actors() const { return impl_->actors; }
const std::vector<ContactEvent>& World::new_contacts() const { return impl_->new_contacts; }

SignalState World::Signal(const std::string& signal_id, int link_index) const {
  return impl_->traffic.Signal(signal_id, link_index);
}

}  // namespace loopbench::sim
