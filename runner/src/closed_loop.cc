// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/closed_loop.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <tuple>

#include "loopbench/agents/route_navigator.h"
#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/render/bev.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/render/video.h"
#include "loopbench/scenarios/scenario_episode.h"
#include "loopbench/scenarios/sim_world.h"
#include "loopbench/sim/world.h"

#include "scripted_actor.h"
#include "visibility_log.h"

namespace loopbench::runner {

namespace {

sim::WorldParams MakeWorldParams(const PreparedEpisode& episode, const Pose2& ego_start) {
  sim::WorldParams params;
  params.net_file = episode.spec.town;
  params.seed = MixSeed(episode.spec.seed, "traffic");
  params.ego_start = ego_start;
  params.background_vehicles = episode.spec.background_vehicles;
  // The suite's `background:` (sim::BackgroundMode); parked cars come with BackgroundActivity.
  if (episode.spec.background_mode == "bench2drive") {
    params.background_mode = sim::BackgroundMode::kBench2Drive;
    for (const routes::ParkingSlot& slot : episode.network->ParkingSlots()) {
      params.parking_slots.push_back(slot.pose);
    }
  }
  params.background_pedestrians = episode.spec.background_pedestrians;
  // SUMO then knows the ego's links, so traffic on minor roads yields to it at junctions.
  for (const RoutePoint& point : episode.header.route.points) {
    params.ego_route.push_back(point.pose.position);
  }
  return params;
}

/// Starts the world, turning any failure into a SimulationError.
std::unique_ptr<sim::World> StartWorld(const PreparedEpisode& episode, const Pose2& ego_start) {
  try {
    return std::make_unique<sim::World>(MakeWorldParams(episode, ego_start));
  } catch (const std::exception& error) {
    throw SimulationError(std::string("simulation set-up: ") + error.what());
  }
}

/// Resolves the route's scenario on its map (nullopt for a plain route).
std::optional<scenarios::ScenarioEpisode> MakeScenario(const PreparedEpisode& episode) {
  if (!episode.spec.scenario) return std::nullopt;
  try {
    return scenarios::ScenarioEpisode(episode.spec.scenario, *episode.network, episode.header.route,
                                      MixSeed(episode.spec.seed, "scenario"));
  } catch (const std::exception& error) {
    throw ScenarioRefusedError(error.what());
  }
}

/// The point `s` m along a lane's centre line (clamped to its ends).
Vec2 PointAlong(const routes::Lane& lane, double s) {
  for (std::size_t i = 1; i < lane.shape.size(); ++i) {
    const double step = Distance(lane.shape[i - 1], lane.shape[i]);
    if (s <= step && step > 0.0)
      return lane.shape[i - 1] + (lane.shape[i] - lane.shape[i - 1]) * (s / step);
    s -= step;
  }
  return lane.shape.back();
}

/// What the outside-lanes and stop-sign criteria ask of the map (metrics::LaneFacts), from the
/// nearest driving and parking lanes; the 0.5 m look-ahead (first successor at lane ends) only
/// within 4 m of a stop sign, as RunningStopTest's quick distance test needs no more.
LaneFacts MakeLaneFacts(const routes::RoadNetwork& network, const Pose2& pose,
                        const std::vector<StopSign>& stop_signs) {
  LaneFacts facts;
  facts.known = true;
  const auto driving = network.NearestLane(pose, routes::LaneType::kDriving);
  if (driving) {
    const routes::Lane& lane = network.lanes()[static_cast<std::size_t>(driving->lane)];
    facts.driving_lane = driving->lane;
    facts.driving_distance = Distance(pose.position, driving->projection.position);
    facts.driving_width = lane.width;
    facts.driving_heading = driving->projection.heading;
    facts.driving_in_junction = lane.internal;
  }
  if (const auto parking = network.NearestLane(pose, routes::LaneType::kParking)) {
    facts.parking_distance = Distance(pose.position, parking->projection.position);
    facts.parking_width = network.lanes()[static_cast<std::size_t>(parking->lane)].width;
  }
  if (!driving) return facts;
  const Vec2 start = driving->projection.position;
  bool near_stop = false;
  for (const StopSign& sign : stop_signs)
    near_stop = near_stop || Distance(sign.centre, start) <= 4.0;
  if (!near_stop) return facts;
  facts.lookahead.push_back(start);
  int lane = driving->lane;
  double s = driving->s;
  for (int i = 0; i < 8; ++i) {
    s += 0.5;
    while (s > network.lanes()[static_cast<std::size_t>(lane)].length) {
      const auto next = network.ConnectionsFrom(lane);
      if (next.empty()) return facts;
      s -= network.lanes()[static_cast<std::size_t>(lane)].length;
      lane = next.front()->via_lane >= 0 ? next.front()->via_lane : next.front()->to_lane;
    }
    facts.lookahead.push_back(PointAlong(network.lanes()[static_cast<std::size_t>(lane)], s));
  }
  return facts;
}

/// The render weather of a Bench2Drive weather id; clear noon (weather 0) for none or unknown.
WeatherParameters EpisodeWeather(int weather_id) {
  return render::Bench2DriveWeather(weather_id).value_or(WeatherParameters{});
}

/// A stop sign beside each stop-sign line of the town, 1 m right of the line, facing traffic.
std::vector<render::SceneProp> StopSignProps(const routes::RoadNetwork& network) {
  std::vector<render::SceneProp> props;
  for (const routes::StopSignLine& line : network.StopSigns()) {
    const Vec2 right = line.right - line.pose.position;
    const double half_width = Norm(right);
    if (half_width <= 0.0) continue;
    render::SceneProp sign;
    sign.kind = render::PropKind::kStopSign;
    sign.pose.position = line.right + right * (1.0 / half_width);
    sign.pose.heading = WrapAngle(line.pose.heading + std::numbers::pi);
    sign.length = 0.1;
    sign.width = 0.75;
    sign.height = 2.1;
    props.push_back(sign);
  }
  return props;
}

/// Whether every camera the mosaic tiles is in `rig` (then the video reuses those images).
bool HasMosaicCameras(const std::vector<CameraSpec>& rig) {
  for (const std::string& id : render::MosaicLayout{}.order) {
    if (std::none_of(rig.begin(), rig.end(),
                     [&](const CameraSpec& camera) { return camera.id == id; })) {
      return false;
    }
  }
  return true;
}

/// "collisions_vehicle @ 12.3 s".
std::string InfractionText(const metrics::InfractionDetail& detail) {
  char time[32];
  std::snprintf(time, sizeof time, " @ %.1f s", TickToSeconds(detail.tick));
  return detail.key + time;
}

}  // namespace

/// The cameras and pictures of one episode: the OSMesa renderer, the planner's images and the
/// video's, rendered at most once per world tick (the images of the state after tick t serve
/// both tick t's video frame and tick t + 1's observation).
struct CameraState {
  std::unique_ptr<render::CameraRenderer> renderer;
  std::vector<CameraSpec> planner_rig;
  std::vector<CameraImage> planner_images;
  /// The planner's own memory for its pixels (Planner::ImageBuffers), rendered into with no
  /// copy; planner_images then hold no pixels. Empty: the pixels go into planner_images.
  std::vector<std::span<std::byte>> planner_buffers;
  std::vector<render::SceneProp> props;
  WeatherParameters weather;
  std::optional<Tick> rendered_tick;

  // Video (when `writer` is set).
  VideoOptions video;
  std::unique_ptr<render::VideoWriter> writer;
  std::unique_ptr<render::BevRenderer> bev;
  std::vector<CameraSpec> video_rig;  ///< Empty when the planner's images are reused.
  std::vector<CameraImage> video_images;
  std::vector<Vec2> ego_trail;
  std::vector<std::string> infractions;
  /// evaluator.Details() entries already looked at (key, tick, message): the list is in the
  /// record's order, grouped by criterion, so new entries are not simply the last ones.
  std::set<std::tuple<std::string, Tick, std::string>> details_seen;
  RoadOption command{RoadOption::kLaneFollow};
};

struct ClosedLoop::Impl {
  const PreparedEpisode& episode;
  agents::Planner& planner;
  std::vector<RoutePoint> global_plan;
  agents::RouteNavigator navigator;
  metrics::RouteEvaluator evaluator;
  Trace trace;
  std::vector<ScriptedActorController> actors;
  std::optional<scenarios::ScenarioEpisode> scenario;  ///< Null for a plain route.
  std::unique_ptr<sim::World> world;
  std::unique_ptr<scenarios::ScenarioWorld> scenario_world;  ///< Over `world`, for `scenario`.
  scenarios::ScenarioTickResult scenario_state;              ///< After the last tick.
  /// One per stop line of the route, as the world shows them now: read once per tick, after
  /// the step, and used both for that tick's record and the next tick's observation.
  std::vector<SignalState> signals;
  std::optional<CameraState> cameras;  ///< Only when the planner asks for cameras or for video.
  std::unique_ptr<VisibilityLog> visibility;  ///< Only for --visibility.

  Impl(const PreparedEpisode& e, agents::Planner& p, const metrics::CriteriaParams& criteria)
      : episode(e),
        planner(p),
        global_plan(agents::DownsampleRoute(e.header.route)),
        navigator(global_plan),
        evaluator(e.header, criteria),
        scenario(MakeScenario(e)),
        world(StartWorld(e, scenario && scenario->ego_start()
                                ? *scenario->ego_start()
                                : e.header.route.points.front().pose)) {
    trace.header = e.header;
    if (scenario) {
      scenario_world = scenarios::MakeSimWorld(*world, *e.network);
      try {
        scenario->Start(*scenario_world);
      } catch (const std::exception& error) {
        throw ScenarioRefusedError(error.what());
      }
    }
    for (const auto& actor_spec : e.spec.actors) {
      const sim::ScriptedActorSpec spec{actor_spec.kind, actor_spec.pose, actor_spec.length,
                                        actor_spec.width};
      actors.emplace_back(actor_spec, world->AddScriptedActor(spec));
    }
    ReadSignals();
  }

  // The scenario acts on the world it was started with: stop it first, the world last.
  ~Impl() {
    scenario.reset();
    scenario_world.reset();
    world.reset();
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void ReadSignals() {
    signals.clear();
    for (const StopLine& line : episode.header.stop_lines) {
      signals.push_back(world->Signal(line.signal_id, line.link_index));
    }
  }

  /// Creates the renderer (and the video files) in this process. @throws AgentSensorError for
  /// a rig the renderer refuses, SimulationError when OSMesa or the video cannot start.
  void StartCameras(const SensorRequest& request, const VideoOptions& video) {
    if (request.cameras.empty() && video.dir.empty()) return;
    CameraState& state = cameras.emplace();
    state.planner_rig = request.cameras;
    state.weather = EpisodeWeather(episode.spec.weather);
    state.props = StopSignProps(*episode.network);
    try {
      render::CameraRendererOptions options;
      options.seed = MixSeed(episode.spec.seed, "town");
      state.renderer = std::make_unique<render::CameraRenderer>(*episode.network, options);
    } catch (const std::exception& error) {
      throw SimulationError(std::string("cameras: ") + error.what());
    }
    if (!state.planner_rig.empty()) {
      try {
        render::CheckRig(state.planner_rig);
      } catch (const std::exception& error) {
        throw AgentSensorError(std::string("planner sensors: ") + error.what());
      }
    }
    if (video.dir.empty()) return;
    state.video = video;
    if (!HasMosaicCameras(state.planner_rig)) {
      for (CameraSpec camera : Bench2DriveCameraRig()) {
        camera.width = video.camera_width;
        camera.height = video.camera_height;
        state.video_rig.push_back(camera);
      }
    }
    try {
      state.bev = std::make_unique<render::BevRenderer>(
          *episode.network, render::BevParams{0.25, video.bev_size, video.bev_size});
      state.writer = std::make_unique<render::VideoWriter>(video.dir / (video.stem + ".avi"));
    } catch (const std::exception& error) {
      throw SimulationError(std::string("video: ") + error.what());
    }
  }

  /// Takes the memory the planner lends for its pixels, when it lends some and the video does
  /// not tile the planner's images (the mosaic reads CameraImage::bgra). After Reset.
  void UsePlannerImageBuffers() {
    if (!cameras || cameras->planner_rig.empty() ||
        (cameras->writer && cameras->video_rig.empty())) {
      return;
    }
    std::vector<std::span<std::byte>> buffers;
    try {
      buffers = planner.ImageBuffers();
    } catch (const std::exception& error) {
      throw AgentSetupError(std::string("planner image buffers: ") + error.what());
    }
    if (buffers.empty()) return;
    const std::vector<CameraSpec>& rig = cameras->planner_rig;
    bool fit = buffers.size() == rig.size();
    for (std::size_t c = 0; fit && c < rig.size(); ++c) {
      fit = buffers[c].size() >=
            static_cast<std::size_t>(rig[c].width) * static_cast<std::size_t>(rig[c].height) * 4;
    }
    if (!fit) {
      throw AgentSetupError("planner image buffers: " + std::to_string(buffers.size()) +
                            " buffers do not fit its " + std::to_string(rig.size()) +
                            " cameras (one per camera, width*height*4 bytes each)");
    }
    cameras->planner_buffers = std::move(buffers);
  }

  /// Renders the cameras from the world as it is now, unless already done for this tick.
  void RenderCameras() {
    CameraState& state = *cameras;
    if (state.rendered_tick == world->tick()) return;
    render::SceneSnapshot snapshot;
    snapshot.ego = world->ego();
    snapshot.actors = world->actors();
    snapshot.stop_lines = episode.header.stop_lines;
    snapshot.signals = signals;
    snapshot.props = state.props;
    snapshot.weather = state.weather;
    snapshot.frame = world->tick();
    try {
      if (!state.planner_rig.empty()) {
        if (state.planner_buffers.empty()) {
          state.renderer->Render(snapshot, state.planner_rig, state.planner_images);
        } else {
          state.renderer->RenderInto(snapshot, state.planner_rig, state.planner_buffers,
                                     state.planner_images);
        }
      }
      if (!state.video_rig.empty()) {
        state.renderer->Render(snapshot, state.video_rig, state.video_images);
      }
    } catch (const std::exception& error) {
      throw SimulationError(std::string("cameras: ") + error.what());
    }
    state.rendered_tick = world->tick();
  }

  /// One video frame of the state after this tick, and a still when it registered an infraction.
  void WriteVideoFrame() {
    if (!cameras || !cameras->writer) return;
    CameraState& state = *cameras;
    RenderCameras();
    const EgoState& ego = world->ego();
    state.ego_trail.push_back(ego.pose.position);
    const std::vector<metrics::InfractionDetail> details = evaluator.Details();
    // Stills, the red frame and the overlay's list only for real infractions, not for the
    // periodic min-speed entries.
    std::string still_key;  // the first new one names the still
    for (const metrics::InfractionDetail& detail : details) {
      if (!state.details_seen.emplace(detail.key, detail.tick, detail.message).second) continue;
      if (!render::InfractionWantsStill(detail.key)) continue;
      state.infractions.push_back(InfractionText(detail));
      if (still_key.empty()) still_key = detail.key;
    }
    const bool infraction_now = !still_key.empty();
    render::BevFrame frame;
    frame.centre = ego.pose.position;
    frame.ego = ego;
    frame.actors = world->actors();
    frame.stop_lines = episode.header.stop_lines;
    frame.signals = signals;
    frame.route = &episode.header.route;
    frame.ego_trail = state.ego_trail;
    const render::BgrImage bev{state.bev->width(), state.bev->height(), state.bev->Render(frame)};
    render::FrameOverlay overlay;
    overlay.time = TickToSeconds(world->tick());
    overlay.speed = ego.forward_speed();
    overlay.command = std::string(ToString(state.command));
    overlay.planner = state.video.planner;
    overlay.infractions = state.infractions;
    overlay.infraction_now = infraction_now;
    render::MosaicLayout layout;
    layout.tile_width = state.video.camera_width;
    const auto& images = state.video_rig.empty() ? state.planner_images : state.video_images;
    try {
      const render::BgrImage mosaic = render::ComposeMosaic(images, bev, overlay, layout);
      state.writer->Write(mosaic);
      if (infraction_now) {
        // <route>_infraction_<tick>_<key>.png, e.g. r1_infraction_812_collisions_vehicle.png.
        std::string name = state.video.stem;
        name += "_infraction_";
        name += std::to_string(world->tick());
        name += "_";
        name += still_key;
        name += ".png";
        render::WritePng(state.video.dir / name, mosaic);
      }
    } catch (const std::exception& error) {
      throw SimulationError(std::string("video: ") + error.what());
    }
  }

  /// Visibility ground truth of the world after this tick (--visibility).
  void WriteVisibility() {
    if (!visibility) return;
    render::SceneSnapshot snapshot;
    snapshot.ego = world->ego();
    snapshot.actors = world->actors();
    snapshot.stop_lines = episode.header.stop_lines;
    snapshot.signals = signals;
    snapshot.props = StopSignProps(*episode.network);
    std::vector<std::pair<ActorId, std::string>> names;
    if (scenario) {
      for (const auto& actor : scenario->actors()) names.emplace_back(actor.id, actor.name);
    }
    try {
      visibility->Write(world->tick(), snapshot, names);
    } catch (const std::exception& error) {
      throw SimulationError(std::string("visibility: ") + error.what());
    }
  }

  agents::Observation Observe() {
    agents::Observation observation;
    observation.tick = world->tick();
    observation.time = TickToSeconds(world->tick());
    observation.ego = world->ego();
    agents::FillEgoSensors(observation);
    const RoutePoint& target = navigator.Update(observation.ego.pose.position);
    observation.target_point = target.pose.position;
    observation.command = target.option;
    observation.global_plan = &global_plan;
    if (planner.privileged()) {
      observation.dense_route = &episode.header.route;
      observation.actors = &world->actors();
      observation.stop_lines = &episode.header.stop_lines;
      observation.signals = &signals;
      observation.stop_signs = &episode.header.stop_signs;
    }
    if (cameras) {
      cameras->command = observation.command;
      if (!cameras->planner_rig.empty()) {
        RenderCameras();
        for (const CameraImage& image : cameras->planner_images) {
          observation.cameras.push_back(&image);
        }
      }
    }
    return observation;
  }

  TickRecord Record() const {
    TickRecord record;
    record.tick = world->tick();
    record.ego = world->ego();
    record.contacts = world->new_contacts();
    record.signals = signals;
    double speed_sum = 0.0;
    for (const ActorView& actor : world->actors()) {
      if (!actor.background || actor.kind != ActorKind::kVehicle) continue;
      ++record.background_vehicle_count;
      speed_sum += Norm(actor.velocity);
    }
    if (record.background_vehicle_count > 0) {
      record.background_mean_speed = speed_sum / record.background_vehicle_count;
    }
    record.lane = MakeLaneFacts(*episode.network, record.ego.pose, episode.header.stop_signs);
    if (scenario) RecordScenario(&record);
    return record;
  }

  /// What the scenario decided this tick, in the terms of the route criteria.
  void RecordScenario(TickRecord* record) const {
    record->blocked_test_active = !scenario_state.suspend_agent_blocked;
    record->wrong_direction_test_active = scenario_state.wrong_direction_test;
    for (const scenarios::CriterionEvent& event : scenario_state.events) {
      if (event.criterion == "scenario_timeout" && event.failed) ++record->scenario_timeouts;
      if (event.criterion != "yield_to_emergency_vehicle") continue;
      // The metrics criterion judges the ego against the vehicle's pose as the test ends.
      for (const auto& declared : scenario->scenario().criteria) {
        if (declared.name != "yield_to_emergency_vehicle") continue;
        if (const auto* vehicle = scenario->FindActor(declared.actor)) {
          record->emergency_vehicle_checks.push_back({vehicle->id, vehicle->pose});
        }
      }
    }
    // Yield tests still running: judged again if the route ends before their scenario does.
    if (!scenario->triggered() || scenario->ended()) return;
    for (const auto& declared : scenario->scenario().criteria) {
      if (declared.name != "yield_to_emergency_vehicle") continue;
      const auto* vehicle = scenario->FindActor(declared.actor);
      if (vehicle != nullptr && vehicle->visible && !vehicle->removed) {
        record->emergency_vehicles_active.push_back({vehicle->id, vehicle->pose});
      }
    }
  }

  VehicleControl Plan() {
    VehicleControl control;
    try {
      control = planner.Step(Observe());
      ValidateControl(control);
    } catch (const std::exception& error) {
      throw AgentError(std::string("planner: ") + error.what());
    }
    // ControlLoss: the scenario perturbs what the planner asked for.
    control.throttle = std::clamp(control.throttle + scenario_state.throttle_noise, 0.0, 1.0);
    control.steer = std::clamp(control.steer + scenario_state.steer_noise, -1.0, 1.0);
    return control;
  }

  void StepWorld(const VehicleControl& control) {
    for (auto& actor : actors) {
      actor.Step(world->ego().pose.position, kTickSeconds);
      world->SetActorPose(actor.id(), actor.pose(), actor.velocity());
    }
    try {
      world->Step(control);
    } catch (const std::exception& error) {
      throw SimulationError(std::string("simulation: ") + error.what());
    }
    if (!scenario) return;
    try {
      scenario_state = scenario->Tick(world->tick(), world->ego(), world->actors());
    } catch (const InputError& error) {
      throw ScenarioRefusedError(error.what());
    } catch (const std::exception& error) {
      throw SimulationError(std::string("scenario: ") + error.what());
    }
  }
};

ClosedLoop::ClosedLoop(const PreparedEpisode& episode, agents::Planner& planner,
                       const metrics::CriteriaParams& criteria)
    : ClosedLoop(episode, planner, criteria, VideoOptions{}) {}

ClosedLoop::ClosedLoop(const PreparedEpisode& episode, agents::Planner& planner,
                       const metrics::CriteriaParams& criteria, const VideoOptions& video)
    : impl_(std::make_unique<Impl>(episode, planner, criteria)) {
  SensorRequest request;
  try {
    request = planner.sensors();
    agents::ValidateSensorRequest(request);
  } catch (const std::exception& error) {
    throw AgentSensorError(std::string("planner sensors: ") + error.what());
  }
  impl_->StartCameras(request, video);
  if (!video.visibility_file.empty()) {
    try {
      impl_->visibility = std::make_unique<VisibilityLog>(video.visibility_file, *episode.network,
                                                          MixSeed(episode.spec.seed, "town"));
    } catch (const std::exception& error) {
      throw SimulationError(std::string("visibility: ") + error.what());
    }
  }
  try {
    planner.Reset(MixSeed(episode.spec.seed, "agent"));
  } catch (const std::exception& error) {
    throw AgentSetupError(std::string("planner set-up: ") + error.what());
  }
  impl_->UsePlannerImageBuffers();
}

ClosedLoop::~ClosedLoop() = default;

metrics::EndReason ClosedLoop::Tick() {
  impl_->StepWorld(impl_->Plan());
  impl_->ReadSignals();
  impl_->trace.ticks.push_back(impl_->Record());
  const metrics::EndReason reason = impl_->evaluator.Update(impl_->trace.ticks.back());
  impl_->WriteVideoFrame();
  impl_->WriteVisibility();
  return reason;
}

agents::Observation ClosedLoop::Observe() { return impl_->Observe(); }
const Trace& ClosedLoop::trace() const { return impl_->trace; }
const metrics::RouteEvaluator& ClosedLoop::evaluator() const { return impl_->evaluator; }
const std::vector<ActorView>& ClosedLoop::actors() const { return impl_->world->actors(); }

}  // namespace loopbench::runner
