/* Test plugin: behaviour chosen by the config string (the text after "path.so:"):
 *   ""                drive straight at about 5 m/s (control)
 *   "trajectory"      drive straight by a 5 m/s trajectory
 *   "fail_step=N"     step() returns an error at step N
 *   "nan_step=N"      step() returns steer = NaN at step N
 *   "range_step=N"    step() returns throttle = 2 at step N
 *   "fail_reset"      reset() returns an error
 *   "bad_config"      create() refuses its config
 *   "bad_sensors"     sensors() asks for a camera with a 0-degree field of view
 *   "one_camera"      sensors() asks for CAM_FRONT; step() checks it got it
 * Built three ways: normally, against plugin_abi_v0.h (TEST_PLUGIN_OLD_HEADER), and without
 * the entry symbol (TEST_PLUGIN_NO_ENTRY). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef TEST_PLUGIN_OLD_HEADER
#include "plugin_abi_v0.h"
#define LOOPBENCH_OK 0
#define LOOPBENCH_ERROR 1
static int old_create(const char* c, void** out, char* e, int32_t n) {
  (void)c;
  (void)e;
  (void)n;
  *out = malloc(1);
  return LOOPBENCH_OK;
}
static void old_destroy(void* p) { free(p); }
static int old_reset(void* p, uint64_t s, char* e, int32_t n) {
  (void)p;
  (void)s;
  (void)e;
  (void)n;
  return LOOPBENCH_OK;
}
static int old_step(void* p, const void* o, void* a, char* e, int32_t n) {
  (void)p;
  (void)o;
  (void)a;
  (void)e;
  (void)n;
  return LOOPBENCH_OK;
}
static const loopbench_agent_api_v0 kApi = {sizeof(loopbench_agent_api_v0),
                                            LOOPBENCH_AGENT_ABI_VERSION,
                                            "old-plugin",
                                            old_create,
                                            old_destroy,
                                            old_reset,
                                            old_step};
LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v0* loopbench_agent_entry(void) { return &kApi; }
#else
#include "loopbench/agents/plugin_abi.h"

typedef struct test_planner {
  char mode[64];
  long at;
  long steps;
} test_planner;

static int test_create(const char* config, void** out, char* err, int32_t err_size) {
  if (strcmp(config, "bad_config") == 0) {
    snprintf(err, (size_t)err_size, "config 'bad_config' is not understood");
    return LOOPBENCH_BAD_CONFIG;
  }
  test_planner* self = (test_planner*)calloc(1, sizeof(test_planner));
  const char* eq = strchr(config, '=');
  const size_t len = eq != NULL ? (size_t)(eq - config) : strlen(config);
  memcpy(self->mode, config, len < sizeof(self->mode) - 1 ? len : sizeof(self->mode) - 1);
  self->at = eq != NULL ? strtol(eq + 1, NULL, 10) : -1;
  *out = self;
  return LOOPBENCH_OK;
}

static void test_destroy(void* instance) { free(instance); }

static int test_sensors(void* instance, loopbench_sensor_request_v1* out, char* err,
                        int32_t err_size) {
  (void)err;
  (void)err_size;
  const test_planner* self = (const test_planner*)instance;
  if (strcmp(self->mode, "bad_sensors") == 0 || strcmp(self->mode, "one_camera") == 0) {
    out->num_cameras = 1;
    snprintf(out->cameras[0].id, sizeof(out->cameras[0].id), "CAM_FRONT");
    out->cameras[0].x = 0.8;
    out->cameras[0].z = 1.6;
    out->cameras[0].width = 1600;
    out->cameras[0].height = 900;
    out->cameras[0].fov = strcmp(self->mode, "bad_sensors") == 0 ? 0.0 : 70.0;
  }
  return LOOPBENCH_OK;
}

static int test_reset(void* instance, uint64_t seed, char* err, int32_t err_size) {
  test_planner* self = (test_planner*)instance;
  (void)seed;
  self->steps = 0;
  if (strcmp(self->mode, "fail_reset") == 0) {
    snprintf(err, (size_t)err_size, "deliberate reset failure");
    return LOOPBENCH_ERROR;
  }
  return LOOPBENCH_OK;
}

static int test_step(void* instance, const loopbench_observation_v1* obs, loopbench_action_v1* out,
                     char* err, int32_t err_size) {
  test_planner* self = (test_planner*)instance;
  ++self->steps;
  if (strcmp(self->mode, "fail_step") == 0 && self->steps == self->at) {
    snprintf(err, (size_t)err_size, "deliberate step failure at step %ld", self->steps);
    return LOOPBENCH_ERROR;
  }
  if (strcmp(self->mode, "one_camera") == 0 &&
      (obs->num_cameras != 1 || strcmp(obs->cameras[0].id, "CAM_FRONT") != 0 ||
       obs->cameras[0].bgra == NULL)) {
    snprintf(err, (size_t)err_size, "expected one CAM_FRONT image, got %d", obs->num_cameras);
    return LOOPBENCH_BAD_OBSERVATION;
  }
  if (strcmp(self->mode, "trajectory") == 0) {
    out->kind = LOOPBENCH_ACTION_TRAJECTORY;
    out->num_waypoints = 6;
    out->waypoint_spacing_s = 0.5;
    for (int i = 0; i < 6; ++i) {
      out->waypoints[2 * i] = 0.0;
      out->waypoints[2 * i + 1] = 2.5 * (i + 1);
    }
    return LOOPBENCH_OK;
  }
  out->kind = LOOPBENCH_ACTION_CONTROL;
  out->throttle = obs->speed < 5.0 ? 0.5 : 0.0;
  if (strcmp(self->mode, "nan_step") == 0 && self->steps == self->at) out->steer = NAN;
  if (strcmp(self->mode, "range_step") == 0 && self->steps == self->at) out->throttle = 2.0;
  return LOOPBENCH_OK;
}

static const loopbench_agent_api_v1 kApi = {sizeof(loopbench_agent_api_v1),
                                            LOOPBENCH_AGENT_ABI_VERSION,
                                            "test-plugin",
                                            0u,
                                            test_create,
                                            test_destroy,
                                            test_sensors,
                                            test_reset,
                                            test_step};

#ifndef TEST_PLUGIN_NO_ENTRY
LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* loopbench_agent_entry(void) { return &kApi; }
#else
LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* some_other_name(void) { return &kApi; }
#endif
#endif
