/* SPDX-FileCopyrightText: 2026 The loopbench authors
 * SPDX-License-Identifier: Apache-2.0
 *
 * Example planner plugin in plain C: follows the global plan by pure pursuit at a constant
 * cruise speed and reacts to nothing else. Built by the tree as
 * build/examples/plugin_example/libloopbench_example_plugin.so; run it with
 *
 *   build/bin/loopbench run --agent build/examples/plugin_example/libloopbench_example_plugin.so
 *   build/bin/loopbench run --agent
 * build/examples/plugin_example/libloopbench_example_plugin.so:speed=5
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "loopbench/agents/plugin_abi.h"

typedef struct example_planner {
  double cruise_speed; /* m/s */
  uint64_t seed;
} example_planner;

static int example_create(const char* config, void** out, char* err, int32_t err_size) {
  example_planner* self = (example_planner*)calloc(1, sizeof(example_planner));
  if (self == NULL) {
    snprintf(err, (size_t)err_size, "out of memory");
    return LOOPBENCH_ERROR;
  }
  self->cruise_speed = 7.0;
  if (config != NULL && config[0] != '\0') {
    char* end = NULL;
    if (strncmp(config, "speed=", 6) != 0 ||
        !((self->cruise_speed = strtod(config + 6, &end)) > 0.0) || *end != '\0') {
      snprintf(err, (size_t)err_size, "config '%s': expected speed=<m/s>, e.g. speed=6", config);
      free(self);
      return LOOPBENCH_BAD_CONFIG;
    }
  }
  *out = self;
  return LOOPBENCH_OK;
}

static void example_destroy(void* instance) { free(instance); }

static int example_reset(void* instance, uint64_t seed, char* err, int32_t err_size) {
  (void)err;
  (void)err_size;
  ((example_planner*)instance)->seed = seed;
  return LOOPBENCH_OK;
}

static int example_step(void* instance, const loopbench_observation_v1* obs,
                        loopbench_action_v1* out, char* err, int32_t err_size) {
  const example_planner* self = (const example_planner*)instance;
  if (obs->num_global_plan < 2) {
    snprintf(err, (size_t)err_size, "the observation has no global plan");
    return LOOPBENCH_BAD_OBSERVATION;
  }
  const loopbench_route_point_v1* plan = obs->global_plan;
  const int n = obs->num_global_plan;
  /* The plan segment nearest the ego, then the point `lookahead` m further along the plan. */
  int best = 0;
  double best_d = 1e18, best_t = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double ax = plan[i].x, ay = plan[i].y;
    const double dx = plan[i + 1].x - ax, dy = plan[i + 1].y - ay;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((obs->ego_x - ax) * dx + (obs->ego_y - ay) * dy) / len2 : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    const double px = ax + t * dx - obs->ego_x, py = ay + t * dy - obs->ego_y;
    if (px * px + py * py < best_d) {
      best_d = px * px + py * py;
      best = i;
      best_t = t;
    }
  }
  const double lookahead = 4.0 + 0.6 * obs->speed;
  double left = lookahead;
  double aim_x = plan[n - 1].x, aim_y = plan[n - 1].y;
  double remaining = 0.0; /* m of plan left from the ego's projection */
  int found = 0;
  for (int i = best; i + 1 < n; ++i) {
    const double dx = plan[i + 1].x - plan[i].x, dy = plan[i + 1].y - plan[i].y;
    const double len = sqrt(dx * dx + dy * dy);
    const double start = i == best ? best_t * len : 0.0;
    remaining += len - start;
    if (!found && len - start >= left) {
      const double t = (start + left) / (len > 0.0 ? len : 1.0);
      aim_x = plan[i].x + t * dx;
      aim_y = plan[i].y + t * dy;
      found = 1;
    } else if (!found) {
      left -= len - start;
    }
  }
  /* Pure pursuit from the rear axle (wheelbase 2.875 m, steer 1 = 1.2217 rad). */
  const double c = cos(obs->ego_heading), s = sin(obs->ego_heading);
  const double rx = obs->ego_x - 1.4375 * c, ry = obs->ego_y - 1.4375 * s;
  const double fx = (aim_x - rx) * c + (aim_y - ry) * s;
  const double lx = -(aim_x - rx) * s + (aim_y - ry) * c;
  const double d2 = fx * fx + lx * lx > 1e-6 ? fx * fx + lx * lx : 1e-6;
  double steer = -atan(2.875 * 2.0 * lx / d2) / 1.2217; /* CARLA: positive right */
  steer = steer > 1.0 ? 1.0 : (steer < -1.0 ? -1.0 : steer);

  double desired = self->cruise_speed;
  const double ease = sqrt(2.0 * 1.5 * (remaining > 0.0 ? remaining : 0.0));
  if (ease < desired) desired = ease;
  const double error = desired - obs->speed;
  out->kind = LOOPBENCH_ACTION_CONTROL;
  out->steer = steer;
  if (error >= 0.0) {
    out->throttle = 0.3 + 0.3 * error > 0.75 ? 0.75 : 0.3 + 0.3 * error;
  } else {
    out->brake = -0.3 * error > 1.0 ? 1.0 : -0.3 * error;
  }
  if (desired < 0.5) {
    out->throttle = 0.0;
    out->brake = 1.0;
  }
  return LOOPBENCH_OK;
}

static const loopbench_agent_api_v1 kApi = {
    sizeof(loopbench_agent_api_v1),
    LOOPBENCH_AGENT_ABI_VERSION,
    "example-c-plugin",
    0u, /* not privileged: reads only the global plan, ego state and speedometer */
    example_create,
    example_destroy,
    NULL, /* sensors: no cameras */
    example_reset,
    example_step,
};

LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* loopbench_agent_entry(void) { return &kApi; }
