// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "loopbench/common/error.h"
#include "loopbench/common/random.h"

#include "contact_detector.h"
#include "sumo_traffic.h"

namespace loopbench::sim {
namespace {

// Background vehicles within this of the ego count as "on its road" for the Stop hooks.
constexpr double kRoadHookRange = 100.0;   // m
constexpr double kSameDirection = 0.7854;  // rad (45 degrees)
constexpr double kEgoLaneHalfWidth = 1.6;  // m
// RouteScenario's parked cars (scenario-catalogue.md 1.4).
constexpr double kParkedRouteRange = 100.0;  // m from the route a slot is used
constexpr double kParkedSpawnRange = 450.0;  // m from the ego it is filled
constexpr double kParkedScenarioGap = 10.0;  // m from a scenario actor it is left empty
constexpr Tick kParkedUpdateTicks = 20;      // how often slots are looked at (1 s)

double DistanceToPolyline(const std::vector<Vec2>& line, Vec2 point) {
  if (line.size() == 1) return Distance(line.front(), point);
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    best = std::min(best, Distance(point, ProjectOntoSegment(point, line[i], line[i + 1]).point));
  }
  return best;
}

std::array<Vec2, 4> Corners(const Pose2& pose, double length, double width) {
  const double l = 0.5 * length;
  const double w = 0.5 * width;
  return {pose.ToWorld({l, w}), pose.ToWorld({-l, w}), pose.ToWorld({-l, -w}),
          pose.ToWorld({l, -w})};
}

// Separating-axis test of two oriented boxes; touching does not count.
bool BoxesOverlap(const Pose2& a, double a_length, double a_width, const Pose2& b, double b_length,
                  double b_width) {
  const std::array<Vec2, 4> ca = Corners(a, a_length, a_width);
  const std::array<Vec2, 4> cb = Corners(b, b_length, b_width);
  const std::array<Vec2, 4> axes = {a.Forward(), a.Left(), b.Forward(), b.Left()};
  for (const Vec2 axis : axes) {
    double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
    for (const Vec2 p : ca) {
      a_min = std::min(a_min, Dot(p, axis));
      a_max = std::max(a_max, Dot(p, axis));
    }
    for (const Vec2 p : cb) {
      b_min = std::min(b_min, Dot(p, axis));
      b_max = std::max(b_max, Dot(p, axis));
    }
    if (a_max <= b_min || b_max <= a_min) return false;
  }
  return true;
}

/// What the world shows of a newly added actor.
ActorView ViewOf(const ActorSpec& spec, ActorId id, bool background) {
  ActorView view;
  view.id = id;
  view.kind = spec.kind;
  view.subtype = spec.subtype;
  view.pose = spec.pose;
  view.length = spec.length;
  view.width = spec.width;
  view.height = spec.height;
  view.lights_on = spec.lights_on;
  view.background = background;
  return view;
}

}  // namespace

struct World::Impl final : ControllerContext {
  explicit Impl(const WorldParams& params)
      : net_file(params.net_file.string()),
        seed(params.seed),
        ego_model(params.ego, params.ego_start, params.ego_start_speed),
        contacts(params.ego_start.position),
        traffic(SumoTrafficParams{params.net_file, params.seed, params.background_vehicles,
                                  params.background_radius, params.ego_start, params.ego.length,
                                  params.ego.width, params.ego_route,
                                  params.background_mode == BackgroundMode::kBench2Drive,
                                  params.background_pedestrians},
                [this] { return ActorId{next_actor_id++}; }) {
    for (const Pose2& slot : params.parking_slots) {
      const bool near_route =
          params.ego_route.empty() ||
          DistanceToPolyline(params.ego_route, slot.position) <= kParkedRouteRange;
      slots.push_back(Slot{slot, near_route ? SlotState::kWaiting : SlotState::kUnused, ActorId{}});
    }
  }

  enum class SlotState { kUnused, kWaiting, kFilled };
  struct Slot {
    Pose2 pose;
    SlotState state{SlotState::kUnused};
    ActorId parked;
  };

  /// A scripted actor: its body pose and size, and the view (footprint with an open door).
  struct Scripted {
    ActorView view;
    Pose2 body_pose;
    double body_width{0.0};
    double door_extent{0.0};
  };

  std::string net_file;
  std::uint64_t seed{0};
  // Declared before the traffic: its id allocator uses it during construction.
  std::uint32_t next_actor_id{1};
  Tick tick_now{0};
  EgoModel ego_model;
  ContactDetector contacts;
  SumoTraffic traffic;
  std::map<ActorId, Scripted> scripted;  // by id
  std::vector<ActorView> actor_views;    // every actor, sorted by id
  std::vector<ContactEvent> contacts_now;
  std::vector<std::unique_ptr<Controller>> controllers;  // in the order added
  std::uint64_t controllers_added{0};
  std::vector<ActorView> snapshot;  // what controllers see this tick
  std::vector<Slot> slots;          // parking slots, as given
  std::map<ActorId, ActorView> parked;

  /// Fills the parking slots the ego has come near (once each; parked cars never move).
  void FillSlots() {
    const EgoState& e = ego_model.state();
    bool changed = false;
    for (Slot& slot : slots) {
      if (slot.state != SlotState::kWaiting ||
          Distance(slot.pose.position, e.pose.position) > kParkedSpawnRange)
        continue;
      ActorSpec spec = ActorSpec::Of(ActorSubtype::kParkedCar, slot.pose, "parked");
      bool blocked = BoxesOverlap(spec.pose, spec.length, spec.width, e.pose, e.length, e.width);
      for (const auto& [id, record] : scripted) {
        blocked = blocked ||
                  Distance(record.view.pose.position, slot.pose.position) <= kParkedScenarioGap;
      }
      if (blocked) continue;  // tried again later
      const ActorView view = ViewOf(spec, ActorId{next_actor_id++}, /*background=*/true);
      parked[view.id] = view;
      slot.parked = view.id;
      slot.state = SlotState::kFilled;
      changed = true;
    }
    if (changed) RebuildActors();
  }

  /// A scenario actor at `point` takes the parking slots within 10 m (RouteScenario skips them).
  void VacateSlotsNear(Vec2 point) {
    for (Slot& slot : slots) {
      if (slot.state == SlotState::kUnused ||
          Distance(slot.pose.position, point) > kParkedScenarioGap)
        continue;
      if (slot.state == SlotState::kFilled) parked.erase(slot.parked);
      slot.state = SlotState::kUnused;
    }
  }

  void RebuildActors() {
    actor_views.clear();
    const std::vector<ActorView>& driven = traffic.actors();
    actor_views.reserve(driven.size() + scripted.size() + parked.size());
    actor_views.insert(actor_views.end(), driven.begin(), driven.end());
    for (const auto& [id, record] : scripted) actor_views.push_back(record.view);
    for (const auto& [id, view] : parked) actor_views.push_back(view);
    std::sort(actor_views.begin(), actor_views.end(),
              [](const ActorView& a, const ActorView& b) { return a.id < b.id; });
  }

  static void UpdateFootprint(Scripted* record) {
    ActorView& view = record->view;
    view.pose = record->body_pose;
    view.width = record->body_width;
    view.door_extent = view.door == DoorSide::kNone ? 0.0 : record->door_extent;
    if (view.door != DoorSide::kNone) {
      view.width += record->door_extent;
      const double side = view.door == DoorSide::kLeft ? 1.0 : -1.0;
      view.pose.position =
          view.pose.position + view.pose.Left() * (0.5 * side * record->door_extent);
    }
  }

  Scripted& FindScripted(ActorId id, const char* what) {
    const auto it = scripted.find(id);
    if (it == scripted.end())
      throw std::invalid_argument(std::string(what) + ": not a scripted actor");
    return it->second;
  }

  /// Why `spec` cannot be added, or empty.
  std::string Refusal(const ActorSpec& spec) const {
    if (!std::isfinite(spec.pose.position.x) || !std::isfinite(spec.pose.position.y) ||
        !std::isfinite(spec.pose.heading)) {
      return "its pose is not finite";
    }
    if (!(spec.length > 0.0) || !(spec.width > 0.0) || !(spec.height > 0.0)) {
      return "its size must be positive";
    }
    const double off = traffic.DistanceOffLanes(spec.pose.position);
    if (off > spec.max_distance_off_lane) {
      return "off the map: " + std::to_string(off) + " m from the nearest lane (at most " +
             std::to_string(spec.max_distance_off_lane) + " m)";
    }
    const EgoState& e = ego_model.state();
    if (BoxesOverlap(spec.pose, spec.length, spec.width, e.pose, e.length, e.width)) {
      return "it overlaps the ego";
    }
    for (const auto& [id, record] : scripted) {
      const ActorView& other = record.view;
      if (BoxesOverlap(spec.pose, spec.length, spec.width, other.pose, other.length, other.width)) {
        return "it overlaps actor " + std::to_string(id.value) + " (" +
               std::string(ToString(other.subtype)) + ")";
      }
    }
    return {};
  }

  ActorId Add(const ActorSpec& spec) {
    const ActorId id{next_actor_id++};
    Scripted record;
    record.view = ViewOf(spec, id, /*background=*/false);
    record.body_pose = spec.pose;
    record.body_width = spec.width;
    record.door_extent = spec.door_extent;
    // Background vehicles it lands on make way (BackgroundActivity clears spawn points too).
    for (const ActorView& other : traffic.actors()) {
      if (BoxesOverlap(spec.pose, spec.length, spec.width, other.pose, other.length, other.width)) {
        traffic.RemoveDriven(other.id);
      }
    }
    scripted[id] = record;
    traffic.AddMirrored(id, spec.kind, spec.pose, spec.length, spec.width);
    RebuildActors();
    return id;
  }

  // ControllerContext.
  Tick tick() const override { return tick_now; }
  const std::vector<ActorView>& actors() const override { return snapshot; }
  SignalState Signal(const std::string& signal_id, int link_index) const override {
    return traffic.Signal(signal_id, link_index);
  }
  const std::vector<ContactEvent>& new_contacts() const override { return contacts_now; }
  ActorId TrySpawn(const ActorSpec& spec) override {
    if (!Refusal(spec).empty()) return ActorId{};
    return Add(spec);
  }
  void Remove(ActorId id) override {
    scripted.erase(id);
    traffic.RemoveMirrored(id);
    RebuildActors();
  }
  void SetPose(ActorId id, const Pose2& pose, Vec2 velocity) override {
    const auto it = scripted.find(id);
    if (it == scripted.end()) return;
    it->second.body_pose = pose;
    it->second.view.velocity = velocity;
    UpdateFootprint(&it->second);
  }
  const EgoState& ego() const override { return ego_model.state(); }
};

World::World(const WorldParams& params) : impl_(std::make_unique<Impl>(params)) {}

World::~World() = default;

ActorId World::AddScriptedActor(const ScriptedActorSpec& spec) {
  ActorSpec full;
  full.kind = spec.kind;
  full.subtype = spec.kind == ActorKind::kPedestrian ? ActorSubtype::kPedestrian
                 : spec.kind == ActorKind::kStatic   ? ActorSubtype::kOther
                                                     : ActorSubtype::kCar;
  full.height = Blueprint(full.subtype).height;
  full.pose = spec.pose;
  full.length = spec.length;
  full.width = spec.width;
  // The old entry point checks nothing: its callers place actors where they please.
  impl_->VacateSlotsNear(spec.pose.position);
  return impl_->Add(full);
}

ActorId World::AddActor(const ActorSpec& spec) {
  impl_->VacateSlotsNear(spec.pose.position);
  const std::string refusal = impl_->Refusal(spec);
  if (!refusal.empty()) {
    throw InputError(impl_->net_file, "actor '" + spec.name + "'", refusal);
  }
  return impl_->Add(spec);
}

void World::SetDoor(ActorId id, DoorSide side) {
  Impl::Scripted& record = impl_->FindScripted(id, "SetDoor");
  record.view.door = side;
  Impl::UpdateFootprint(&record);
  impl_->RebuildActors();
}

void World::SetLights(ActorId id, bool on) {
  impl_->FindScripted(id, "SetLights").view.lights_on = on;
  impl_->RebuildActors();
}

const ActorView* World::FindActor(ActorId id) const {
  const std::vector<ActorView>& actors = impl_->actor_views;
  const auto it = std::lower_bound(actors.begin(), actors.end(), id,
                                   [](const ActorView& a, ActorId b) { return a.id < b; });
  return it != actors.end() && it->id == id ? &*it : nullptr;
}

void World::SetActorPose(ActorId id, const Pose2& pose, Vec2 velocity) {
  if (impl_->scripted.count(id) == 0)
    throw std::invalid_argument("SetActorPose: not a scripted actor");
  impl_->SetPose(id, pose, velocity);
}

void World::RemoveActor(ActorId id) { impl_->Remove(id); }

ActorId World::AddTrafficVehicle(const Pose2& pose, double speed) {
  return impl_->traffic.AddTrafficVehicle(pose, speed);
}

ActorId World::AddTrafficVehicle(const Pose2& pose, double speed, Vec2 destination) {
  return impl_->traffic.AddTrafficVehicle(pose, speed, &destination);
}

Controller& World::AddController(std::unique_ptr<Controller> controller) {
  LOOPBENCH_DEMAND(controller != nullptr);
  Impl& impl = *impl_;
  impl.snapshot = impl.actor_views;
  const std::uint64_t seed =
      MixSeed(MixSeed(impl.seed, std::string_view("sim.controller")), impl.controllers_added++);
  controller->Start(impl, seed);
  impl.controllers.push_back(std::move(controller));
  return *impl.controllers.back();
}

void World::RemoveController(const Controller& controller) {
  Impl& impl = *impl_;
  const auto it = std::find_if(impl.controllers.begin(), impl.controllers.end(),
                               [&](const auto& owned) { return owned.get() == &controller; });
  if (it == impl.controllers.end()) return;
  impl.snapshot = impl.actor_views;
  (*it)->Stop(impl);
  impl.controllers.erase(it);
}

void World::FreezeSignal(const std::string& signal_id, int link_index, SignalState state) {
  std::string now = impl_->traffic.SignalString(signal_id);
  if (link_index < 0 || static_cast<std::size_t>(link_index) >= now.size()) {
    throw std::invalid_argument("traffic light '" + signal_id + "' has no link " +
                                std::to_string(link_index));
  }
  char c = 'r';
  switch (state) {
    case SignalState::kRed:
      c = 'r';
      break;
    case SignalState::kYellow:
      c = 'y';
      break;
    case SignalState::kGreen:
      c = 'G';
      break;
    case SignalState::kOff:
      throw std::invalid_argument("a light cannot be frozen off");
  }
  now[static_cast<std::size_t>(link_index)] = c;
  impl_->traffic.HoldSignal(signal_id, now);
}

void World::FreezeSignal(const std::string& signal_id) {
  impl_->traffic.HoldSignal(signal_id, impl_->traffic.SignalString(signal_id));
}

void World::ReleaseSignal(const std::string& signal_id) { impl_->traffic.ResumeSignal(signal_id); }

std::vector<std::string> World::SignalIds() const { return impl_->traffic.SignalIds(); }

void World::SetBackgroundMaxSpeed(double speed) { impl_->traffic.SetMaxSpeed(speed); }

void World::ExtendRoadExit(double space) { impl_->traffic.ExtendRoadExit(space); }

void World::LeaveSpaceInFront(double space) {
  const EgoState& e = impl_->ego_model.state();
  std::vector<ActorId> doomed;
  for (const ActorView& actor : impl_->traffic.actors()) {
    if (actor.kind != ActorKind::kVehicle) continue;
    const Vec2 local = e.pose.ToLocal(actor.pose.position);
    const double gap = local.x - 0.5 * (e.length + actor.length);
    if (local.x > 0.0 && gap < space && std::abs(local.y) < kEgoLaneHalfWidth &&
        std::abs(WrapAngle(actor.pose.heading - e.pose.heading)) < kSameDirection) {
      doomed.push_back(actor.id);
    }
  }
  for (const ActorId id : doomed) impl_->traffic.RemoveDriven(id);
  impl_->traffic.LeaveSpaceAhead(space);
  impl_->RebuildActors();
}

void World::StopVehicles(bool front, bool stop) {
  const EgoState& e = impl_->ego_model.state();
  std::vector<ActorId> chosen;
  for (const ActorView& actor : impl_->traffic.actors()) {
    if (actor.kind != ActorKind::kVehicle) continue;
    const Vec2 local = e.pose.ToLocal(actor.pose.position);
    const bool ahead = local.x > 0.0;
    if (ahead == front && std::abs(local.x) < kRoadHookRange &&
        std::abs(WrapAngle(actor.pose.heading - e.pose.heading)) < kSameDirection) {
      chosen.push_back(actor.id);
    }
  }
  for (const ActorId id : chosen) impl_->traffic.HoldSpeed(id, stop);
}

void World::CloseLaneToBackground(const std::string& lane_id, bool closed) {
  impl_->traffic.CloseLane(lane_id, closed);
}

void World::ClearBackground(Vec2 centre, double radius) {
  std::vector<ActorId> doomed;
  for (const ActorView& actor : impl_->traffic.actors()) {
    if (actor.kind == ActorKind::kVehicle && Distance(actor.pose.position, centre) <= radius) {
      doomed.push_back(actor.id);
    }
  }
  for (const ActorId id : doomed) impl_->traffic.RemoveDriven(id);
  impl_->traffic.BlockSpawns(centre, radius, /*entries_only=*/false, /*blocked=*/true);
  impl_->RebuildActors();
}

void World::FreezeEntries(Vec2 centre, double radius, bool frozen) {
  const EgoState& e = impl_->ego_model.state();
  std::vector<ActorId> chosen;
  for (const ActorView& actor : impl_->traffic.actors()) {
    if (actor.kind != ActorKind::kVehicle || Distance(actor.pose.position, centre) > radius)
      continue;
    const bool ego_road = std::abs(WrapAngle(actor.pose.heading - e.pose.heading)) < kSameDirection;
    if (!ego_road) chosen.push_back(actor.id);
  }
  for (const ActorId id : chosen) impl_->traffic.HoldSpeed(id, frozen);
  impl_->traffic.BlockSpawns(centre, radius, /*entries_only=*/true, frozen);
}

void World::SetBackgroundSpawning(bool on) { impl_->traffic.SetSpawning(on); }

void World::SetOppositeBackground(bool on) { impl_->traffic.SetOppositeSources(on); }

void World::Step(const VehicleControl& control) {
  Impl& impl = *impl_;
  impl.ego_model.Step(control, kTickSeconds);

  // Controllers see the world as the last tick left it (and last tick's contacts).
  if (!impl.controllers.empty()) {
    impl.snapshot = impl.actor_views;
    for (const auto& controller : impl.controllers) controller->Step(impl, kTickSeconds);
  }
  ++impl.tick_now;

  // Mirror the ego and the scripted actors into SUMO, then let SUMO move its traffic.
  const EgoState& ego = impl.ego_model.state();
  impl.traffic.SetEgo(ego.pose, ego.forward_speed());
  for (const auto& [id, record] : impl.scripted) {
    impl.traffic.SetMirroredPose(id, record.body_pose,
                                 Dot(record.view.velocity, record.body_pose.Forward()));
  }
  impl.traffic.Step();
  if (!impl.slots.empty() && impl.tick_now % kParkedUpdateTicks == 1) impl.FillSlots();
  impl.RebuildActors();

  // Contacts of the ego with everyone, at the poses of the end of this tick.
  std::vector<Footprint> footprints;
  footprints.reserve(impl.actor_views.size());
  std::map<ActorId, ActorKind> kinds;
  for (const ActorView& actor : impl.actor_views) {
    footprints.push_back(Footprint{actor.id, actor.kind, actor.pose, actor.length, actor.width});
    kinds[actor.id] = actor.kind;
  }
  const std::vector<ActorId> begun = impl.contacts.Update(
      Footprint{ActorId{}, ActorKind::kVehicle, ego.pose, ego.length, ego.width}, footprints);
  impl.contacts_now.clear();
  for (const ActorId id : begun) {
    impl.contacts_now.push_back(ContactEvent{impl.tick_now, id, kinds.at(id), ego.pose.position});
  }
}

Tick World::tick() const { return impl_->tick_now; }
const EgoState& World::ego() const { return impl_->ego_model.state(); }
const std::vector<ActorView>& World::actors() const { return impl_->actor_views; }
const std::vector<ContactEvent>& World::new_contacts() const { return impl_->contacts_now; }

SignalState World::Signal(const std::string& signal_id, int link_index) const {
  return impl_->traffic.Signal(signal_id, link_index);
}

}  // namespace loopbench::sim
