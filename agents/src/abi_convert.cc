// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "abi_convert.h"

#include <stdexcept>
#include <string>

namespace loopbench::agents {

loopbench_route_point_v1 ToAbi(const RoutePoint& point) {
  return {point.pose.position.x,     point.pose.position.y,
          point.pose.heading,        static_cast<int32_t>(point.option),
          point.in_junction ? 1 : 0, point.speed_limit};
}

namespace {
int32_t ToAbi(SignalState state) {
  switch (state) {
    case SignalState::kRed:
      return LOOPBENCH_SIGNAL_RED;
    case SignalState::kYellow:
      return LOOPBENCH_SIGNAL_YELLOW;
    case SignalState::kGreen:
      return LOOPBENCH_SIGNAL_GREEN;
    case SignalState::kOff:
      break;
  }
  return LOOPBENCH_SIGNAL_OFF;
}

int32_t ToAbi(ActorKind kind) {
  switch (kind) {
    case ActorKind::kPedestrian:
      return LOOPBENCH_ACTOR_PEDESTRIAN;
    case ActorKind::kStatic:
      return LOOPBENCH_ACTOR_STATIC;
    case ActorKind::kVehicle:
      break;
  }
  return LOOPBENCH_ACTOR_VEHICLE;
}

int32_t Count(size_t n) { return static_cast<int32_t>(n); }
}  // namespace

const loopbench_observation_v1& AbiObservationBuilder::Build(const Observation& observation) {
  loopbench_observation_v1& v = view_;
  v = {};
  v.struct_size = sizeof(loopbench_observation_v1);
  v.tick = observation.tick;
  v.time_s = observation.time;
  const EgoState& ego = observation.ego;
  v.ego_x = ego.pose.position.x;
  v.ego_y = ego.pose.position.y;
  v.ego_heading = ego.pose.heading;
  v.ego_vx = ego.velocity.x;
  v.ego_vy = ego.velocity.y;
  v.ego_ax = ego.acceleration.x;
  v.ego_ay = ego.acceleration.y;
  v.ego_yaw_rate = ego.yaw_rate;
  v.ego_length = ego.length;
  v.ego_width = ego.width;
  v.speed = observation.speed;
  for (int i = 0; i < 3; ++i) {
    v.imu[i] = observation.imu.accelerometer[i];
    v.imu[3 + i] = observation.imu.gyroscope[i];
  }
  v.imu[6] = observation.imu.compass;
  v.gnss[0] = observation.gnss.latitude;
  v.gnss[1] = observation.gnss.longitude;
  v.gnss[2] = observation.gnss.altitude;
  v.target_x = observation.target_point.x;
  v.target_y = observation.target_point.y;
  const Vec2 target_ego = TargetPointInEgoFrame(observation);
  v.target_ego_x = target_ego.x;
  v.target_ego_y = target_ego.y;
  v.command = static_cast<int32_t>(observation.command);

  // The plan and route are fixed for a route: convert them once.
  if (observation.global_plan != nullptr) {
    if (observation.global_plan != converted_plan_ ||
        global_plan_.size() != observation.global_plan->size()) {
      global_plan_.clear();
      for (const RoutePoint& p : *observation.global_plan) global_plan_.push_back(ToAbi(p));
      converted_plan_ = observation.global_plan;
    }
    v.num_global_plan = Count(global_plan_.size());
    v.global_plan = global_plan_.data();
  }

  cameras_.clear();
  for (const CameraImage* image : observation.cameras) {
    loopbench_image_v1 c{};
    c.id = image->id.c_str();
    c.bgra = image->bgra.data();
    c.width = image->width;
    c.height = image->height;
    c.stride_bytes = image->width * 4;
    for (int i = 0; i < 9; ++i) c.intrinsics[i] = image->intrinsics[i];
    for (int i = 0; i < 16; ++i) c.extrinsics[i] = image->extrinsics[i];
    cameras_.push_back(c);
  }
  v.num_cameras = Count(cameras_.size());
  v.cameras = cameras_.empty() ? nullptr : cameras_.data();

  if (observation.dense_route != nullptr) {
    if (observation.dense_route != converted_route_ ||
        dense_route_.size() != observation.dense_route->points.size()) {
      dense_route_.clear();
      for (const RoutePoint& p : observation.dense_route->points) dense_route_.push_back(ToAbi(p));
      converted_route_ = observation.dense_route;
    }
    v.num_dense_route = Count(dense_route_.size());
    v.dense_route = dense_route_.data();
  }
  if (observation.actors != nullptr) {
    actors_.clear();
    for (const ActorView& a : *observation.actors) {
      actors_.push_back({a.id.value, ToAbi(a.kind), a.pose.position.x, a.pose.position.y,
                         a.pose.heading, a.velocity.x, a.velocity.y, a.length, a.width});
    }
    v.num_actors = Count(actors_.size());
    v.actors = actors_.data();
  }
  if (observation.stop_lines != nullptr) {
    stop_lines_.clear();
    for (size_t k = 0; k < observation.stop_lines->size(); ++k) {
      const StopLine& line = (*observation.stop_lines)[k];
      const SignalState state = observation.signals != nullptr && k < observation.signals->size()
                                    ? (*observation.signals)[k]
                                    : SignalState::kOff;
      stop_lines_.push_back(
          {line.left.x, line.left.y, line.right.x, line.right.y, line.lane_heading, ToAbi(state)});
    }
    v.num_stop_lines = Count(stop_lines_.size());
    v.stop_lines = stop_lines_.data();
  }
  return v;
}

VehicleControl ActionToControl(const loopbench_action_v1& action, PidController& controller,
                               const Observation& observation) {
  if (action.kind == LOOPBENCH_ACTION_CONTROL) {
    VehicleControl control;
    control.steer = action.steer;
    control.throttle = action.throttle;
    control.brake = action.brake;
    control.hand_brake = action.hand_brake != 0;
    control.reverse = action.reverse != 0;
    return control;
  }
  if (action.kind != LOOPBENCH_ACTION_TRAJECTORY) {
    throw std::runtime_error("action kind " + std::to_string(action.kind) +
                             " is neither LOOPBENCH_ACTION_CONTROL (0) nor _TRAJECTORY (1)");
  }
  if (action.num_waypoints < 2 || action.num_waypoints > LOOPBENCH_MAX_WAYPOINTS) {
    throw std::runtime_error("trajectory with " + std::to_string(action.num_waypoints) +
                             " waypoints; give 2 to " + std::to_string(LOOPBENCH_MAX_WAYPOINTS));
  }
  Trajectory trajectory;
  trajectory.spacing = action.waypoint_spacing_s == 0.0 ? 0.5 : action.waypoint_spacing_s;
  for (int32_t i = 0; i < action.num_waypoints; ++i) {
    trajectory.waypoints.push_back({action.waypoints[2 * i], action.waypoints[2 * i + 1]});
  }
  return controller.Control(trajectory, observation.ego.forward_speed(),
                            TargetPointInEgoFrame(observation));
}

}  // namespace loopbench::agents
