/* SPDX-FileCopyrightText: 2026 The loopbench authors
 * SPDX-License-Identifier: Apache-2.0
 *
 * loopbench planner plugin ABI: pure C, one header, no C++ types. A plugin is a shared library
 * exporting one function, LOOPBENCH_AGENT_ENTRY_SYMBOL, that returns a table of function
 * pointers. Load it with `loopbench run --agent path/to/plugin.so` (or `path.so:CONFIG`).
 * docs/plugin_abi.md is the guide; examples/plugin_template/ is a project to start from.
 *
 * Versioning: abi_version is the major version; the loader refuses any other. Fields are only
 * ever appended to the structs (the major version stays), and each struct's struct_size says
 * how many bytes of it the writer knew: read only fields that lie within struct_size.
 *
 * Frames and units: SI throughout. The world frame is x east, y north, heading in rad
 * counter-clockwise from east. The ego frame of trajectories and target_point_ego is
 * Bench2DriveZoo's: x right, y forward. Steer is CARLA's: positive to the right.
 *
 * Lifetime: every pointer in an observation is borrowed and valid during that step() call
 * only. Calls come from one thread, never concurrently for one instance.
 */
#ifndef LOOPBENCH_AGENTS_PLUGIN_ABI_H_
#define LOOPBENCH_AGENTS_PLUGIN_ABI_H_

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LOOPBENCH_AGENT_ABI_VERSION 1
#define LOOPBENCH_AGENT_ENTRY_SYMBOL "loopbench_agent_entry"

#if defined(__GNUC__)
#define LOOPBENCH_AGENT_EXPORT __attribute__((visibility("default")))
#else
#define LOOPBENCH_AGENT_EXPORT
#endif

/* Return codes of every int-returning call. On anything but LOOPBENCH_OK the plugin writes a
 * NUL-terminated message into err (err_size bytes, at least 256); the route then ends as
 * "Failed - Agent crashed" (step) or "Failed - Agent couldn't be set up" (create, reset). */
#define LOOPBENCH_OK 0
#define LOOPBENCH_ERROR 1           /* anything else */
#define LOOPBENCH_BAD_CONFIG 2      /* create(): the config string is wrong */
#define LOOPBENCH_BAD_OBSERVATION 3 /* step(): the observation lacks what the plugin needs */

/* Flags of loopbench_agent_api_v1.flags. */
#define LOOPBENCH_AGENT_PRIVILEGED 1u /* reads dense route, actors, stop lines */

#define LOOPBENCH_MAX_CAMERAS 8 /* Bench2Drive's SENSORS track: rgb <= 8 */
#define LOOPBENCH_MAX_WAYPOINTS 32
#define LOOPBENCH_CAMERA_ID_SIZE 32

/* One camera asked for, CARLA's vehicle frame (x forward, y right, z up; m, degrees). */
typedef struct loopbench_camera_spec_v1 {
  char id[LOOPBENCH_CAMERA_ID_SIZE]; /* NUL-terminated, e.g. "CAM_FRONT" */
  double x, y, z, roll, pitch, yaw;
  int32_t width, height; /* pixels */
  double fov;            /* horizontal, degrees */
} loopbench_camera_spec_v1;

typedef struct loopbench_sensor_request_v1 {
  uint32_t struct_size; /* set by the loader before sensors() */
  int32_t num_cameras;  /* 0..LOOPBENCH_MAX_CAMERAS */
  loopbench_camera_spec_v1 cameras[LOOPBENCH_MAX_CAMERAS];
} loopbench_sensor_request_v1;

/* A camera image, borrowed. BGRA8 (CARLA's layout), row-major, top row first. */
typedef struct loopbench_image_v1 {
  const char* id;
  const uint8_t* bgra;
  int32_t width, height, stride_bytes;
  double intrinsics[9];  /* row-major K, pixels */
  double extrinsics[16]; /* row-major camera-to-ego, CARLA vehicle frame */
} loopbench_image_v1;

/* RoadOption values are CARLA's: VOID -1, LEFT 1, RIGHT 2, STRAIGHT 3, LANEFOLLOW 4,
 * CHANGELANELEFT 5, CHANGELANERIGHT 6. */
typedef struct loopbench_route_point_v1 {
  double x, y, heading; /* world frame */
  int32_t road_option;
  int32_t in_junction;
  double speed_limit; /* m/s */
} loopbench_route_point_v1;

#define LOOPBENCH_ACTOR_VEHICLE 0
#define LOOPBENCH_ACTOR_PEDESTRIAN 1
#define LOOPBENCH_ACTOR_STATIC 2

typedef struct loopbench_actor_v1 {
  uint32_t id;
  int32_t kind; /* LOOPBENCH_ACTOR_* */
  double x, y, heading, vx, vy, length, width;
} loopbench_actor_v1;

#define LOOPBENCH_SIGNAL_OFF 0
#define LOOPBENCH_SIGNAL_RED 1
#define LOOPBENCH_SIGNAL_YELLOW 2
#define LOOPBENCH_SIGNAL_GREEN 3

typedef struct loopbench_stop_line_v1 {
  double left_x, left_y, right_x, right_y, lane_heading;
  int32_t signal_state; /* LOOPBENCH_SIGNAL_* now */
} loopbench_stop_line_v1;

typedef struct loopbench_observation_v1 {
  uint32_t struct_size;
  int64_t tick;
  double time_s;
  /* Ego, world frame, centre of the bounding box. */
  double ego_x, ego_y, ego_heading, ego_vx, ego_vy, ego_ax, ego_ay, ego_yaw_rate;
  double ego_length, ego_width;
  /* Bench2Drive's sensors: speedometer (m/s along the heading), IMU [acc_x, acc_y, acc_z,
   * gyro_x, gyro_y, gyro_z, compass] in CARLA's vehicle frame, GNSS [lat, lon, alt]. */
  double speed;
  double imu[7];
  double gnss[3];
  /* Navigation: RoutePlanner(4 m, 50 m) target point (world and ego frame) and command. */
  double target_x, target_y;
  double target_ego_x, target_ego_y;
  int32_t command; /* RoadOption value */
  int32_t num_global_plan;
  const loopbench_route_point_v1* global_plan; /* downsampled, 50 m */
  int32_t num_cameras;                         /* as requested, same order */
  const loopbench_image_v1* cameras;
  /* Privileged: zero / NULL unless the plugin set LOOPBENCH_AGENT_PRIVILEGED. */
  int32_t num_dense_route;
  const loopbench_route_point_v1* dense_route;
  int32_t num_actors;
  const loopbench_actor_v1* actors; /* sorted by id */
  int32_t num_stop_lines;
  const loopbench_stop_line_v1* stop_lines;
} loopbench_observation_v1;

#define LOOPBENCH_ACTION_CONTROL 0
#define LOOPBENCH_ACTION_TRAJECTORY 1

/* What step() writes. kind CONTROL: steer [-1, 1], throttle [0, 1], brake [0, 1], hand_brake,
 * reverse. kind TRAJECTORY: num_waypoints (2..LOOPBENCH_MAX_WAYPOINTS) points
 * waypoints[2i] = x (right), waypoints[2i+1] = y (forward), spacing 0.5 s, turned into a control
 * by Bench2DriveZoo's PID controller. Anything non-finite or out of range ends the route as
 * "Failed - Agent crashed". */
typedef struct loopbench_action_v1 {
  uint32_t struct_size; /* set by the loader */
  int32_t kind;
  double steer, throttle, brake;
  int32_t hand_brake, reverse;
  int32_t num_waypoints;
  double waypoint_spacing_s;
  double waypoints[2 * LOOPBENCH_MAX_WAYPOINTS];
} loopbench_action_v1;

typedef struct loopbench_agent_api_v1 {
  uint32_t struct_size; /* sizeof(loopbench_agent_api_v1) as the plugin was built */
  uint32_t abi_version; /* LOOPBENCH_AGENT_ABI_VERSION as the plugin was built */
  const char* name;     /* for messages and the results manifest */
  uint32_t flags;       /* LOOPBENCH_AGENT_* */
  /* Makes an instance. config: the text after "path.so:" on the command line, or "". */
  int (*create)(const char* config, void** out_instance, char* err, int32_t err_size);
  void (*destroy)(void* instance);
  /* Optional (NULL: no cameras). Fills out (struct_size preset by the loader). */
  int (*sensors)(void* instance, loopbench_sensor_request_v1* out, char* err, int32_t err_size);
  /* Before every route; seed is the only entropy the plugin may use. */
  int (*reset)(void* instance, uint64_t seed, char* err, int32_t err_size);
  /* Once per 0.05 s tick. out is zeroed with struct_size set before the call. */
  int (*step)(void* instance, const loopbench_observation_v1* observation, loopbench_action_v1* out,
              char* err, int32_t err_size);
} loopbench_agent_api_v1;

/* The one symbol a plugin exports (named by LOOPBENCH_AGENT_ENTRY_SYMBOL). */
typedef const loopbench_agent_api_v1* (*loopbench_agent_entry_fn)(void);
LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* loopbench_agent_entry(void);

#ifdef __cplusplus
}
#endif

#endif /* LOOPBENCH_AGENTS_PLUGIN_ABI_H_ */
