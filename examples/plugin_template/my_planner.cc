// A loopbench planner plugin template: replace MyPlanner's body with your planner.
//
// The C ABI (loopbench/agents/plugin_abi.h) is the whole contract: a table of C functions,
// an opaque instance pointer, error codes plus a message. C++ lives only inside this file;
// no exception may cross the boundary, so every entry point catches everything.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "loopbench/agents/plugin_abi.h"

namespace {

class MyPlanner {
 public:
  explicit MyPlanner(const std::string& config) {
    if (!config.empty() && config.rfind("speed=", 0) == 0) speed_ = std::stod(config.substr(6));
  }

  void Reset(uint64_t seed) { seed_ = seed; }

  // Writes a trajectory: 6 ego-frame waypoints (x right, y forward), 0.5 s apart, towards the
  // route's target point. loopbench turns it into a control with Bench2Drive's PID controller.
  void Step(const loopbench_observation_v1& obs, loopbench_action_v1& out) {
    const double norm = std::hypot(obs.target_ego_x, obs.target_ego_y);
    const double ux = norm > 1e-6 ? obs.target_ego_x / norm : 0.0;
    const double uy = norm > 1e-6 ? obs.target_ego_y / norm : 1.0;
    out.kind = LOOPBENCH_ACTION_TRAJECTORY;
    out.num_waypoints = 6;
    out.waypoint_spacing_s = 0.5;
    for (int i = 0; i < 6; ++i) {
      const double along = speed_ * 0.5 * (i + 1);
      out.waypoints[2 * i] = ux * along;
      out.waypoints[2 * i + 1] = uy * along;
    }
  }

 private:
  double speed_{5.0};  // m/s
  uint64_t seed_{0};
};

int Fail(const std::exception& error, char* err, int32_t err_size) {
  std::snprintf(err, static_cast<size_t>(err_size), "%s", error.what());
  return LOOPBENCH_ERROR;
}

int Create(const char* config, void** out, char* err, int32_t err_size) {
  try {
    *out = new MyPlanner(config != nullptr ? config : "");
    return LOOPBENCH_OK;
  } catch (const std::exception& error) {
    std::snprintf(err, static_cast<size_t>(err_size), "bad config '%s': %s", config, error.what());
    return LOOPBENCH_BAD_CONFIG;
  }
}

void Destroy(void* instance) { delete static_cast<MyPlanner*>(instance); }

int Sensors(void* /*instance*/, loopbench_sensor_request_v1* out, char* /*err*/,
            int32_t /*err_size*/) {
  out->num_cameras = 0;  // e.g. 1 and fill out->cameras[0] as in Bench2Drive's CAM_FRONT
  return LOOPBENCH_OK;
}

int Reset(void* instance, uint64_t seed, char* err, int32_t err_size) {
  try {
    static_cast<MyPlanner*>(instance)->Reset(seed);
    return LOOPBENCH_OK;
  } catch (const std::exception& error) {
    return Fail(error, err, err_size);
  }
}

int Step(void* instance, const loopbench_observation_v1* obs, loopbench_action_v1* out, char* err,
         int32_t err_size) {
  try {
    static_cast<MyPlanner*>(instance)->Step(*obs, *out);
    return LOOPBENCH_OK;
  } catch (const std::exception& error) {
    return Fail(error, err, err_size);
  }
}

const loopbench_agent_api_v1 kApi = {
    sizeof(loopbench_agent_api_v1),
    LOOPBENCH_AGENT_ABI_VERSION,
    "my-planner",
    0u,  // LOOPBENCH_AGENT_PRIVILEGED to read actors, stop lines and the dense route
    Create,
    Destroy,
    Sensors,
    Reset,
    Step,
};

}  // namespace

extern "C" LOOPBENCH_AGENT_EXPORT const loopbench_agent_api_v1* loopbench_agent_entry(void) {
  return &kApi;
}
