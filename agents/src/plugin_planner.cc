// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "plugin_planner.h"

#include <dlfcn.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "loopbench/agents/plugin_abi.h"
#include "loopbench/agents/trajectory.h"
#include "loopbench/common/error.h"

#include "abi_convert.h"

namespace loopbench::agents {

namespace {

constexpr int32_t kErrorSize = 1024;

/// dlclose on destruction.
struct LibraryHandle {
  void* handle{nullptr};
  explicit LibraryHandle(void* h) : handle(h) {}
  ~LibraryHandle() {
    if (handle != nullptr) dlclose(handle);
  }
  LibraryHandle(const LibraryHandle&) = delete;
  LibraryHandle& operator=(const LibraryHandle&) = delete;
};

class PluginPlanner final : public Planner {
 public:
  PluginPlanner(std::shared_ptr<LibraryHandle> library, const loopbench_agent_api_v1* api,
                void* instance, SensorRequest sensors, std::string sensor_error)
      : library_(std::move(library)),
        api_(api),
        instance_(instance),
        sensors_(std::move(sensors)),
        sensor_error_(std::move(sensor_error)) {}
  ~PluginPlanner() override { api_->destroy(instance_); }
  PluginPlanner(const PluginPlanner&) = delete;
  PluginPlanner& operator=(const PluginPlanner&) = delete;

  void Reset(std::uint64_t seed) override {
    controller_.Reset();
    error_.fill('\0');
    const int code = api_->reset(instance_, seed, error_.data(), kErrorSize);
    if (code != LOOPBENCH_OK) throw std::runtime_error(Message("reset", code));
  }

  VehicleControl Step(const Observation& observation) override {
    const loopbench_observation_v1& view = builder_.Build(observation);
    loopbench_action_v1 action{};
    action.struct_size = sizeof(loopbench_action_v1);
    error_.fill('\0');
    const int code = api_->step(instance_, &view, &action, error_.data(), kErrorSize);
    if (code != LOOPBENCH_OK) throw std::runtime_error(Message("step", code));
    return ActionToControl(action, controller_, observation);
  }

  bool privileged() const override { return (api_->flags & LOOPBENCH_AGENT_PRIVILEGED) != 0; }
  SensorRequest sensors() const override {
    if (!sensor_error_.empty()) throw SensorRequestError(sensor_error_);
    return sensors_;
  }

 private:
  std::string Message(const char* call, int code) {
    error_.back() = '\0';
    const std::string name = api_->name != nullptr ? api_->name : "plugin";
    std::string text = error_[0] != '\0' ? std::string(error_.data()) : "(no message)";
    return name + " " + call + "() returned error " + std::to_string(code) + ": " + text;
  }

  std::shared_ptr<LibraryHandle> library_;  // outlives api_ and instance_
  const loopbench_agent_api_v1* api_;
  void* instance_;
  SensorRequest sensors_;
  std::string sensor_error_;  ///< Why sensors() failed at load time, thrown on sensors().
  PidController controller_;
  AbiObservationBuilder builder_;
  std::array<char, kErrorSize> error_{};
};

SensorRequest ReadSensors(const loopbench_agent_api_v1& api, void* instance,
                          const std::string& path) {
  SensorRequest request;
  if (api.sensors == nullptr) return request;
  loopbench_sensor_request_v1 out{};
  out.struct_size = sizeof(out);
  std::array<char, kErrorSize> error{};
  if (api.sensors(instance, &out, error.data(), kErrorSize) != LOOPBENCH_OK) {
    error.back() = '\0';
    throw SensorRequestError(path + ": sensors() failed: " + error.data());
  }
  if (out.num_cameras < 0 || out.num_cameras > LOOPBENCH_MAX_CAMERAS) {
    throw SensorRequestError(path + ": sensors() gave num_cameras = " +
                             std::to_string(out.num_cameras) + "; allowed 0 to 8");
  }
  for (int32_t i = 0; i < out.num_cameras; ++i) {
    const loopbench_camera_spec_v1& c = out.cameras[i];
    CameraSpec spec;
    spec.id = std::string(c.id, strnlen(c.id, sizeof(c.id)));
    spec.x = c.x;
    spec.y = c.y;
    spec.z = c.z;
    spec.roll = c.roll;
    spec.pitch = c.pitch;
    spec.yaw = c.yaw;
    spec.width = c.width;
    spec.height = c.height;
    spec.fov = c.fov;
    request.cameras.push_back(spec);
  }
  return request;
}

}  // namespace

std::unique_ptr<Planner> LoadPluginPlanner(const std::string& path, const std::string& config) {
  const auto fail = [&](const std::string& reason) -> InputError {
    return InputError(path, "--agent", reason);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw fail(
        "no such plugin file; give the path to a built .so (e.g. "
        "build/examples/plugin_example/libloopbench_example_plugin.so)");
  }
  // A relative path without '/' would make dlopen search the library path instead.
  const std::string open_path = path.find('/') == std::string::npos ? "./" + path : path;
  auto library = std::make_shared<LibraryHandle>(dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (library->handle == nullptr) {
    const char* why = dlerror();
    throw fail(std::string("cannot load the plugin: ") + (why != nullptr ? why : "unknown") +
               "; build it as a shared library for this machine with its dependencies on the "
               "library path");
  }
  dlerror();
  void* symbol = dlsym(library->handle, LOOPBENCH_AGENT_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    throw fail(std::string("the plugin exports no '") + LOOPBENCH_AGENT_ENTRY_SYMBOL +
               "' function; define it with LOOPBENCH_AGENT_EXPORT and extern \"C\" as in "
               "examples/plugin_template/");
  }
  loopbench_agent_entry_fn entry = nullptr;
  static_assert(sizeof(entry) == sizeof(symbol));
  std::memcpy(&entry, &symbol, sizeof(entry));  // POSIX: object to function pointer
  const loopbench_agent_api_v1* api = entry();
  if (api == nullptr) throw fail("the plugin's entry function returned NULL");
  if (api->abi_version != LOOPBENCH_AGENT_ABI_VERSION) {
    throw fail("the plugin was built against plugin ABI version " +
               std::to_string(api->abi_version) + " but this loopbench speaks version " +
               std::to_string(LOOPBENCH_AGENT_ABI_VERSION) +
               "; rebuild the plugin against this loopbench's "
               "agents/include/loopbench/agents/plugin_abi.h");
  }
  if (api->struct_size < sizeof(loopbench_agent_api_v1)) {
    throw fail("the plugin's function table is " + std::to_string(api->struct_size) +
               " bytes, smaller than version " + std::to_string(LOOPBENCH_AGENT_ABI_VERSION) +
               "'s " + std::to_string(sizeof(loopbench_agent_api_v1)) +
               "; rebuild it against this loopbench's plugin_abi.h");
  }
  if (api->create == nullptr || api->destroy == nullptr || api->reset == nullptr ||
      api->step == nullptr) {
    throw fail(
        "the plugin's table lacks create, destroy, reset or step (only sensors may be "
        "NULL)");
  }
  void* instance = nullptr;
  std::array<char, kErrorSize> error{};
  const int code = api->create(config.c_str(), &instance, error.data(), kErrorSize);
  if (code != LOOPBENCH_OK || instance == nullptr) {
    error.back() = '\0';
    throw fail("create() failed with error " + std::to_string(code) + ": " +
               (error[0] != '\0' ? error.data() : "(no message)") +
               (code == LOOPBENCH_BAD_CONFIG ? " (fix the text after '.so:')" : ""));
  }
  // A bad sensor request fails each route as Bench2Drive does ("Agent's sensors were
  // invalid"), not the whole run.
  SensorRequest sensors;
  std::string sensor_error;
  try {
    sensors = ReadSensors(*api, instance, path);
  } catch (const SensorRequestError& sensors_failed) {
    sensor_error = sensors_failed.what();
  }
  return std::make_unique<PluginPlanner>(std::move(library), api, instance, std::move(sensors),
                                         std::move(sensor_error));
}

}  // namespace loopbench::agents
