/* SPDX-FileCopyrightText: 2026 The loopbench authors
 * SPDX-License-Identifier: Apache-2.0
 *
 * A plugin that crashes on some routes: config "MODE TICK Y". On a route where the ego is south
 * of y = Y (metres) at observation tick TICK, step() then does MODE:
 *   segv   writes through a null pointer
 *   abort  calls abort()
 *   hang   never returns
 * Otherwise it drives straight at about 5 m/s. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "loopbench/agents/plugin_abi.h"

typedef struct crash_planner {
  char mode[16];
  long long tick;
  double south_of;
} crash_planner;

static int crash_create(const char* config, void** out, char* err, int32_t err_size) {
  crash_planner* self = (crash_planner*)calloc(1, sizeof(crash_planner));
  if (sscanf(config, "%15s %lld %lf", self->mode, &self->tick, &self->south_of) != 3) {
    snprintf(err, (size_t)err_size, "config must be 'MODE TICK Y', got '%s'", config);
    free(self);
    return LOOPBENCH_BAD_CONFIG;
  }
  *out = self;
  return LOOPBENCH_OK;
}

static void crash_destroy(void* instance) { free(instance); }

static int crash_sensors(void* instance, loopbench_sensor_request_v1* out, char* err,
                         int32_t err_size) {
  (void)instance;
  (void)out;
  (void)err;
  (void)err_size;
  return LOOPBENCH_OK;
}

static int crash_reset(void* instance, uint64_t seed, char* err, int32_t err_size) {
  (void)instance;
  (void)seed;
  (void)err;
  (void)err_size;
  return LOOPBENCH_OK;
}

static int crash_step(void* instance, const loopbench_observation_v1* obs, loopbench_action_v1* out,
                      char* err, int32_t err_size) {
  const crash_planner* self = (const crash_planner*)instance;
  (void)err;
  (void)err_size;
  if (obs->tick == self->tick && obs->ego_y < self->south_of) {
    if (strcmp(self->mode, "segv") == 0) {
      volatile int* nowhere = NULL;
      *nowhere = 1;
    } else if (strcmp(self->mode, "abort") == 0) {
      abort();
    } else {
      for (;;) pause();
    }
  }
  out->kind = LOOPBENCH_ACTION_CONTROL;
  out->throttle = obs->speed < 5.0 ? 0.5 : 0.0;
  return LOOPBENCH_OK;
}

static const loopbench_agent_api_v1 kApi = {sizeof(loopbench_agent_api_v1),
                                            LOOPBENCH_AGENT_ABI_VERSION,
                                            "crash-plugin",
                                            0u,
                                            crash_create,
                                            crash_destroy,
                                            crash_sensors,
                                            crash_reset,
                                            crash_step};

LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* loopbench_agent_entry(void) { return &kApi; }
