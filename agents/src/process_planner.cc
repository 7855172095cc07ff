// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/process_planner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "loopbench/agents/sensors.h"
#include "loopbench/agents/trajectory.h"
#include "loopbench/common/error.h"

extern char** environ;

namespace loopbench::agents {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kProtocolVersion = 1;
constexpr std::uint32_t kMaxMessageBytes = 64u << 20;
constexpr int kChildSocketFd = 3;
constexpr int kChildShmFd = 4;
constexpr const char* kProtocolDoc = "docs/planner_protocol.md";

/// A failure of the process or the protocol; the process is unusable afterwards.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An error the planner itself reported (a protocol "error" message): its process is healthy.
class AgentReported : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An fd closed on destruction.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { Close(); }
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      Close();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  int get() const { return fd_; }
  void Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_{-1};
};

/// Moves an fd above the low numbers so that dup2 onto 3 and 4 in the child never meets it.
int Raise(int fd) {
  if (fd < 0) return fd;
  const int raised = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  ::close(fd);
  return raised;
}

std::string Errno(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

std::string DescribeStatus(int status) {
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    std::string text = "exited with status " + std::to_string(code);
    if (code == 127) text += " (the shell found no such command)";
    if (code == 126) text += " (the command is not executable)";
    return text;
  }
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

/// One child process speaking the protocol over a socket.
class Child {
 public:
  Child(const std::string& command, int shm_fd) {
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
      throw ProtocolError(Errno("socketpair"));
    }
    socket_ = Fd(Raise(fds[0]));
    Fd child_end(Raise(fds[1]));

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 2, 1);  // stdout: prints must not reach fd 3
    posix_spawn_file_actions_adddup2(&actions, child_end.get(), kChildSocketFd);
    posix_spawn_file_actions_adddup2(&actions, shm_fd, kChildShmFd);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    // Its own process group, so that killing it also kills what the shell started.
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);

    std::vector<std::string> env_strings;
    for (char** e = environ; *e != nullptr; ++e) {
      if (std::strncmp(*e, "LOOPBENCH_AGENT_FD=", 19) == 0) continue;
      if (std::strncmp(*e, "LOOPBENCH_SHM_FD=", 17) == 0) continue;
      env_strings.emplace_back(*e);
    }
    env_strings.push_back("LOOPBENCH_AGENT_FD=" + std::to_string(kChildSocketFd));
    env_strings.push_back("LOOPBENCH_SHM_FD=" + std::to_string(kChildShmFd));
    env_strings.push_back("LOOPBENCH_PROTOCOL=" + std::to_string(kProtocolVersion));
    std::vector<char*> envp;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::string sh = "/bin/sh", dash_c = "-c", cmd = command;
    char* argv[] = {sh.data(), dash_c.data(), cmd.data(), nullptr};

    const int rc = posix_spawn(&pid_, "/bin/sh", &actions, &attributes, argv, envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (rc != 0) {
      pid_ = -1;
      throw ProtocolError(std::string("cannot start /bin/sh: ") + std::strerror(rc));
    }
  }

  ~Child() { Kill(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Asks the process to close, then kills its group if it is still there after `grace`.
  void Close(std::chrono::milliseconds grace) {
    if (pid_ <= 0) return;
    try {
      Send(Json{{"type", "close"}}.dump());
    } catch (const ProtocolError&) {
    }
    const auto deadline = Clock::now() + grace;
    while (Clock::now() < deadline) {
      if (Reap(false)) return;
      usleep(2000);
    }
    Kill();
  }

  void Kill() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);
    Reap(true);
  }

  void Send(const std::string& body) {
    if (body.size() > kMaxMessageBytes) throw ProtocolError("message too large to send");
    const auto n = static_cast<std::uint32_t>(body.size());
    const unsigned char header[4] = {
        static_cast<unsigned char>(n & 0xFF), static_cast<unsigned char>((n >> 8) & 0xFF),
        static_cast<unsigned char>((n >> 16) & 0xFF), static_cast<unsigned char>((n >> 24) & 0xFF)};
    SendAll(header, 4);
    SendAll(body.data(), body.size());
  }

  /// The next message, or throws ProtocolError on timeout, end of stream or a bad frame.
  /// `during` names what we waited for, for messages.
  std::string Receive(double timeout_s, const std::string& during) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout_s));
    unsigned char header[4];
    ReceiveAll(header, 4, deadline, timeout_s, during);
    const std::uint32_t n = std::uint32_t{header[0]} | (std::uint32_t{header[1]} << 8) |
                            (std::uint32_t{header[2]} << 16) | (std::uint32_t{header[3]} << 24);
    if (n > kMaxMessageBytes) {
      throw ProtocolError("malformed message from the agent process in answer to " + during +
                          ": frame length " + std::to_string(n) +
                          " bytes exceeds 64 MiB (is it writing text to fd 3? each message is a "
                          "4-byte little-endian length, then that many bytes of JSON; see " +
                          kProtocolDoc + ")");
    }
    std::string body(n, '\0');
    ReceiveAll(body.data(), n, deadline, timeout_s, during);
    return body;
  }

  /// How the process ended, if it has; waits up to 200 ms for it to finish dying.
  std::string ExitDescription() {
    for (int i = 0; i < 100 && pid_ > 0; ++i) {
      if (Reap(false)) break;
      usleep(2000);
    }
    if (pid_ > 0) return "closed its socket";
    return status_text_;
  }

  bool alive() const { return pid_ > 0; }

 private:
  bool Reap(bool block) {
    if (pid_ <= 0) return true;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, block ? 0 : WNOHANG);
    if (r == pid_) {
      status_text_ = DescribeStatus(status);
      pid_ = -1;
      return true;
    }
    return false;
  }

  void SendAll(const void* data, size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
      const ssize_t sent = ::send(socket_.get(), p, size, MSG_NOSIGNAL);
      if (sent < 0) {
        if (errno == EINTR) continue;
        throw ProtocolError("the agent process " + ExitDescription() +
                            " (sending to it failed: " + std::strerror(errno) + ")");
      }
      p += sent;
      size -= static_cast<size_t>(sent);
    }
  }

  void ReceiveAll(void* data, size_t size, Clock::time_point deadline, double timeout_s,
                  const std::string& during) {
    char* p = static_cast<char*>(data);
    while (size > 0) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) {
        throw ProtocolError("the agent process did not answer " + during + " within " +
                            FormatSeconds(timeout_s) + " s; it was killed");
      }
      pollfd pfd{socket_.get(), POLLIN, 0};
      const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<long>(left.count(), 1000)));
      if (ready < 0) {
        if (errno == EINTR) continue;
        throw ProtocolError(Errno("poll"));
      }
      if (ready == 0) continue;
      const ssize_t got = ::recv(socket_.get(), p, size, 0);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0 && errno != ECONNRESET) throw ProtocolError(Errno("recv"));
      // End of stream, or reset when the process died with our message unread.
      if (got <= 0) {
        throw ProtocolError("the agent process " + ExitDescription() + " before answering " +
                            during + " (its stderr, above, may say why)");
      }
      p += got;
      size -= static_cast<size_t>(got);
    }
  }

  static std::string FormatSeconds(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", s);
    return buffer;
  }

  pid_t pid_{-1};
  Fd socket_;
  std::string status_text_;
};

/// Shared memory for camera images: a memfd the child inherits as fd 4. Growing it maps it
/// anew but keeps the old mapping until destruction, so spans lent into it stay valid.
class ImageMemory {
 public:
  ImageMemory() : fd_(Raise(memfd_create("loopbench-images", MFD_CLOEXEC))) {
    if (fd_.get() < 0) throw std::runtime_error(Errno("memfd_create"));
  }
  ~ImageMemory() {
    for (const auto& [data, size] : mappings_) munmap(data, size);
  }
  ImageMemory(const ImageMemory&) = delete;
  ImageMemory& operator=(const ImageMemory&) = delete;

  int fd() const { return fd_.get(); }
  size_t size() const { return size_; }
  std::uint8_t* data() { return data_; }
  std::byte* bytes() { return reinterpret_cast<std::byte*>(data_); }

  void Reserve(size_t bytes) {
    if (bytes <= size_) return;
    if (ftruncate(fd_.get(), static_cast<off_t>(bytes)) != 0) {
      throw std::runtime_error(Errno("ftruncate of the image shared memory"));
    }
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd_.get(), 0);
    if (p == MAP_FAILED) throw std::runtime_error(Errno("mmap of the image shared memory"));
    data_ = static_cast<std::uint8_t*>(p);
    size_ = bytes;
    mappings_.emplace_back(p, bytes);
  }

 private:
  Fd fd_;
  std::uint8_t* data_{nullptr};
  size_t size_{0};
  std::vector<std::pair<void*, size_t>> mappings_;  ///< The current one last.
};

/// Bytes of camera pixels in the shared memory: each image starts 64-byte aligned.
size_t Aligned(size_t bytes) { return (bytes + 63) / 64 * 64; }

size_t PixelBytes(int width, int height) {
  return static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
}

Json PointsToJson(const std::vector<RoutePoint>& points) {
  Json out = Json::array();
  for (const RoutePoint& p : points) {
    out.push_back({p.pose.position.x, p.pose.position.y, p.pose.heading, static_cast<int>(p.option),
                   p.in_junction, p.speed_limit});
  }
  return out;
}

const char* SignalName(SignalState state) {
  switch (state) {
    case SignalState::kRed:
      return "red";
    case SignalState::kYellow:
      return "yellow";
    case SignalState::kGreen:
      return "green";
    case SignalState::kOff:
      break;
  }
  return "off";
}

/// Reads field `key` of a reply as a number, or throws naming it.
double Number(const Json& message, const char* key, double fallback, bool required) {
  const auto found = message.find(key);
  if (found == message.end()) {
    if (required) throw ProtocolError(std::string("missing field '") + key + "'");
    return fallback;
  }
  if (!found->is_number()) throw ProtocolError(std::string("field '") + key + "' is not a number");
  return found->get<double>();
}

bool Boolean(const Json& message, const char* key) {
  const auto found = message.find(key);
  if (found == message.end()) return false;
  if (!found->is_boolean())
    throw ProtocolError(std::string("field '") + key + "' is not true/false");
  return found->get<bool>();
}

Json Parse(const std::string& body, const std::string& during) {
  try {
    Json message = Json::parse(body);
    if (!message.is_object() || !message.contains("type") || !message["type"].is_string()) {
      throw ProtocolError("not a JSON object with a string 'type'");
    }
    return message;
  } catch (const Json::exception& error) {
    std::string hint;
    if (body.find("NaN") != std::string::npos || body.find("Infinity") != std::string::npos) {
      hint = " (NaN and Infinity are not JSON: the planner produced a non-finite value)";
    }
    throw ProtocolError("malformed message from the agent process in answer to " + during + ": " +
                        error.what() + hint + "; see " + kProtocolDoc);
  } catch (const ProtocolError& error) {
    throw ProtocolError("malformed message from the agent process in answer to " + during + ": " +
                        error.what() + "; see " + kProtocolDoc);
  }
}

class ProcessPlanner final : public Planner {
 public:
  ProcessPlanner(std::string command, const ProcessPlannerOptions& options)
      : command_(std::move(command)), options_(options) {
    Start();
  }
  ~ProcessPlanner() override {
    if (child_) child_->Close(std::chrono::milliseconds(1000));
  }
  ProcessPlanner(const ProcessPlanner&) = delete;
  ProcessPlanner& operator=(const ProcessPlanner&) = delete;

  void Reset(std::uint64_t seed) override {
    controller_.Reset();
    sent_plan_ = nullptr;
    sent_route_ = nullptr;
    step_ = 0;
    Guard([&] {
      if (!child_ || !child_->alive()) Start();
      child_->Send(Json{{"type", "reset"}, {"seed", seed}}.dump());
      const Json reply = Expect("the reset", options_.setup_timeout, "ready");
      (void)reply;
    });
  }

  VehicleControl Step(const Observation& observation) override {
    ++step_;
    last_debug_.clear();
    const std::string during =
        "step " + std::to_string(step_) + " (tick " + std::to_string(observation.tick) + ")";
    Json reply;
    Guard([&] {
      if (!child_ || !child_->alive()) {
        throw ProtocolError("the agent process is not running (it failed earlier)");
      }
      child_->Send(EncodeStep(observation));
      reply = ExpectReply(during, options_.step_timeout);
    });
    const std::string& type = reply["type"].get_ref<const std::string&>();
    if (const auto debug = reply.find("debug"); debug != reply.end()) {
      last_debug_ = debug->is_string() ? debug->get<std::string>() : debug->dump();
    }
    try {
      if (type == "control") {
        VehicleControl control;
        control.steer = Number(reply, "steer", 0.0, true);
        control.throttle = Number(reply, "throttle", 0.0, true);
        control.brake = Number(reply, "brake", 0.0, true);
        control.hand_brake = Boolean(reply, "hand_brake");
        control.reverse = Boolean(reply, "reverse");
        return control;
      }
      // type == "trajectory" (ExpectReply checked).
      Trajectory trajectory;
      trajectory.spacing = Number(reply, "spacing", 0.5, false);
      const auto found = reply.find("waypoints");
      if (found == reply.end() || !found->is_array()) {
        throw ProtocolError("field 'waypoints' is missing or not an array of [x, y]");
      }
      for (const Json& point : *found) {
        if (!point.is_array() || point.size() != 2 || !point[0].is_number() ||
            !point[1].is_number()) {
          throw ProtocolError("a waypoint is not [x, y] numbers");
        }
        trajectory.waypoints.push_back({point[0].get<double>(), point[1].get<double>()});
      }
      return controller_.Control(trajectory, observation.ego.forward_speed(),
                                 TargetPointInEgoFrame(observation));
    } catch (const ProtocolError& error) {
      // The process is fine; the reply is not. End the route, keep the process.
      throw std::runtime_error("malformed '" + type +
                               "' message from the agent process in answer to " + during + ": " +
                               error.what() + "; see " + kProtocolDoc);
    }
  }

  bool privileged() const override { return privileged_; }
  SensorRequest sensors() const override { return sensors_; }
  /// Camera i's slot of the shared memory: the renderer reads back into it, so images cross
  /// with no copy (docs/planner_protocol.md, "Images").
  std::vector<std::span<std::byte>> ImageBuffers() override { return buffers_; }

  const std::string& last_debug() const { return last_debug_; }

 private:
  /// Starts the process and does the hello; throws ProtocolError.
  void Start() {
    child_.reset();
    child_ = std::make_unique<Child>(command_, images_.fd());
    child_->Send(Json{{"type", "hello"}, {"protocol", kProtocolVersion}}.dump());
    const Json hello = Expect("the hello", options_.setup_timeout, "hello");
    const auto version = hello.find("protocol");
    if (version == hello.end() || !version->is_number_integer() ||
        version->get<int>() != kProtocolVersion) {
      throw ProtocolError("the agent speaks protocol version " +
                          (version == hello.end() ? std::string("(none)") : version->dump()) +
                          " but loopbench speaks version " + std::to_string(kProtocolVersion) +
                          "; update its client (agents/python/loopbench_client.py)");
    }
    try {
      privileged_ = Boolean(hello, "privileged");
      sensors_ = ParseSensors(hello);
    } catch (const ProtocolError& error) {
      throw ProtocolError(std::string("malformed hello from the agent process: ") + error.what() +
                          "; see " + kProtocolDoc);
    }
    LayOutImages();
  }

  /// One fixed slot per requested camera, in request order, sized now so that the mapping (and
  /// the spans ImageBuffers lends) stays put. A rig the harness will refuse gets no slots.
  void LayOutImages() {
    buffers_.clear();
    slot_offsets_.clear();
    if (sensors_.cameras.empty()) return;
    try {
      ValidateSensorRequest(sensors_);
    } catch (const std::exception&) {
      return;  // the route ends as "Agent's sensors were invalid" before any step
    }
    size_t total = 0;
    for (const CameraSpec& camera : sensors_.cameras) {
      total += Aligned(PixelBytes(camera.width, camera.height));
    }
    images_.Reserve(total);
    size_t offset = 0;
    for (const CameraSpec& camera : sensors_.cameras) {
      buffers_.emplace_back(images_.bytes() + offset, PixelBytes(camera.width, camera.height));
      slot_offsets_.push_back(offset);
      offset += Aligned(PixelBytes(camera.width, camera.height));
    }
  }

  static SensorRequest ParseSensors(const Json& hello) {
    SensorRequest request;
    const auto found = hello.find("cameras");
    if (found == hello.end()) return request;
    if (!found->is_array()) throw ProtocolError("field 'cameras' is not an array");
    for (const Json& c : *found) {
      if (!c.is_object()) throw ProtocolError("a camera is not an object");
      CameraSpec spec;
      const auto id = c.find("id");
      if (id == c.end() || !id->is_string()) throw ProtocolError("a camera has no string 'id'");
      spec.id = id->get<std::string>();
      spec.x = Number(c, "x", spec.x, false);
      spec.y = Number(c, "y", spec.y, false);
      spec.z = Number(c, "z", spec.z, false);
      spec.roll = Number(c, "roll", spec.roll, false);
      spec.pitch = Number(c, "pitch", spec.pitch, false);
      spec.yaw = Number(c, "yaw", spec.yaw, false);
      spec.width = static_cast<int>(Number(c, "width", spec.width, false));
      spec.height = static_cast<int>(Number(c, "height", spec.height, false));
      spec.fov = Number(c, "fov", spec.fov, false);
      request.cameras.push_back(spec);
    }
    return request;
  }

  /// Runs `body`; on a protocol failure kills the process (the next Reset starts it again)
  /// and rethrows as runtime_error for the runner.
  template <typename Body>
  void Guard(Body&& body) {
    try {
      body();
    } catch (const AgentReported&) {
      throw;
    } catch (const ProtocolError& error) {
      if (child_) child_->Kill();
      child_.reset();
      throw std::runtime_error(error.what());
    }
  }

  /// The next message; an "error" message becomes a runtime_error with its text.
  Json Receive(const std::string& during, double timeout) {
    Json message = Parse(child_->Receive(timeout, during), during);
    if (message["type"] == "error") {
      const auto text = message.find("message");
      throw AgentReported(
          "the agent process reported an error in answer to " + during + ": " +
          (text != message.end() && text->is_string() ? text->get<std::string>() : message.dump()));
    }
    return message;
  }

  Json Expect(const std::string& what, double timeout, const char* type) {
    const std::string during = what;
    Json message = Receive(during, timeout);
    if (message["type"] != type) {
      throw ProtocolError("malformed message from the agent process in answer to " + during +
                          ": expected type '" + type + "', got " + message["type"].dump() +
                          "; see " + kProtocolDoc);
    }
    return message;
  }

  Json ExpectReply(const std::string& during, double timeout) {
    Json message = Receive(during, timeout);
    if (message["type"] != "control" && message["type"] != "trajectory") {
      throw ProtocolError("malformed message from the agent process in answer to " + during +
                          ": expected type 'control' or 'trajectory', got " +
                          message["type"].dump() + "; see " + kProtocolDoc);
    }
    return message;
  }

  std::string EncodeStep(const Observation& observation) {
    const EgoState& ego = observation.ego;
    const Vec2 target_ego = TargetPointInEgoFrame(observation);
    Json message = {
        {"type", "step"},
        {"tick", observation.tick},
        {"time", observation.time},
        {"ego",
         {{"x", ego.pose.position.x},
          {"y", ego.pose.position.y},
          {"heading", ego.pose.heading},
          {"vx", ego.velocity.x},
          {"vy", ego.velocity.y},
          {"ax", ego.acceleration.x},
          {"ay", ego.acceleration.y},
          {"yaw_rate", ego.yaw_rate},
          {"length", ego.length},
          {"width", ego.width}}},
        {"speed", observation.speed},
        {"imu",
         {observation.imu.accelerometer[0], observation.imu.accelerometer[1],
          observation.imu.accelerometer[2], observation.imu.gyroscope[0],
          observation.imu.gyroscope[1], observation.imu.gyroscope[2], observation.imu.compass}},
        {"gnss",
         {observation.gnss.latitude, observation.gnss.longitude, observation.gnss.altitude}},
        {"target_point", {observation.target_point.x, observation.target_point.y}},
        {"target_point_ego", {target_ego.x, target_ego.y}},
        {"command", static_cast<int>(observation.command)},
        {"command_index", CommandIndex(observation.command)},
    };
    // Fixed for the route: sent on its first step only.
    if (observation.global_plan != nullptr && observation.global_plan != sent_plan_) {
      message["global_plan"] = PointsToJson(*observation.global_plan);
      sent_plan_ = observation.global_plan;
    }
    if (observation.dense_route != nullptr && observation.dense_route != sent_route_) {
      message["dense_route"] = PointsToJson(observation.dense_route->points);
      sent_route_ = observation.dense_route;
    }
    if (!observation.cameras.empty()) {
      // The images one after another, each 64-byte aligned: the slots of LayOutImages when
      // they match the request. An image without pixels was rendered into its slot (no copy);
      // one with pixels (a harness that does not use ImageBuffers) is copied in.
      size_t total = 0;
      for (const CameraImage* image : observation.cameras) {
        total += Aligned(PixelBytes(image->width, image->height));
      }
      images_.Reserve(total);
      Json cameras = Json::array();
      size_t offset = 0;
      for (size_t i = 0; i < observation.cameras.size(); ++i) {
        const CameraImage* image = observation.cameras[i];
        const size_t bytes = PixelBytes(image->width, image->height);
        if (image->bgra.empty()) {
          LOOPBENCH_DEMAND(i < buffers_.size() && slot_offsets_[i] == offset &&
                           buffers_[i].size() == bytes);
        } else {
          LOOPBENCH_DEMAND(image->bgra.size() == bytes);
          std::memcpy(images_.data() + offset, image->bgra.data(), bytes);
        }
        cameras.push_back({{"id", image->id},
                           {"width", image->width},
                           {"height", image->height},
                           {"stride", image->width * 4},
                           {"offset", offset},
                           {"bytes", bytes},
                           {"intrinsics", image->intrinsics},
                           {"extrinsics", image->extrinsics}});
        offset += Aligned(bytes);
      }
      message["cameras"] = std::move(cameras);
      message["shm_size"] = images_.size();
    }
    if (observation.actors != nullptr) {
      Json actors = Json::array();
      for (const ActorView& a : *observation.actors) {
        actors.push_back({{"id", a.id.value},
                          {"kind", std::string(ToString(a.kind))},
                          {"x", a.pose.position.x},
                          {"y", a.pose.position.y},
                          {"heading", a.pose.heading},
                          {"vx", a.velocity.x},
                          {"vy", a.velocity.y},
                          {"length", a.length},
                          {"width", a.width}});
      }
      message["actors"] = std::move(actors);
    }
    if (observation.stop_lines != nullptr) {
      Json lines = Json::array();
      for (size_t k = 0; k < observation.stop_lines->size(); ++k) {
        const StopLine& line = (*observation.stop_lines)[k];
        const SignalState state = observation.signals != nullptr && k < observation.signals->size()
                                      ? (*observation.signals)[k]
                                      : SignalState::kOff;
        lines.push_back({{"left", {line.left.x, line.left.y}},
                         {"right", {line.right.x, line.right.y}},
                         {"lane_heading", line.lane_heading},
                         {"state", SignalName(state)}});
      }
      message["stop_lines"] = std::move(lines);
    }
    // Non-finite observation values (never expected) must not make invalid JSON.
    return message.dump(-1, ' ', false, Json::error_handler_t::replace);
  }

  std::string command_;
  ProcessPlannerOptions options_;
  ImageMemory images_;
  std::unique_ptr<Child> child_;
  bool privileged_{false};
  SensorRequest sensors_;
  std::vector<std::span<std::byte>> buffers_;  ///< One slot per requested camera.
  std::vector<size_t> slot_offsets_;           ///< Where each slot starts.
  std::string last_debug_;
  PidController controller_;
  const std::vector<RoutePoint>* sent_plan_{nullptr};
  const DenseRoute* sent_route_{nullptr};
  std::int64_t step_{0};
};

double EnvSeconds(const char* name, double fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return fallback;
  char* end = nullptr;
  const double seconds = std::strtod(value, &end);
  if (end == value || *end != '\0' || !(seconds > 0.0) || !std::isfinite(seconds)) {
    throw InputError(name, value, "not a positive number of seconds");
  }
  return seconds;
}

}  // namespace

ProcessPlannerOptions ProcessPlannerOptionsFromEnvironment() {
  ProcessPlannerOptions options;
  options.setup_timeout = EnvSeconds("LOOPBENCH_AGENT_SETUP_TIMEOUT", options.setup_timeout);
  options.step_timeout = EnvSeconds("LOOPBENCH_AGENT_STEP_TIMEOUT", options.step_timeout);
  return options;
}

std::string ProcessPlannerDebug(const Planner& planner) {
  const auto* process = dynamic_cast<const ProcessPlanner*>(&planner);
  return process != nullptr ? process->last_debug() : std::string();
}

std::unique_ptr<Planner> MakeProcessPlanner(const std::string& command,
                                            const ProcessPlannerOptions& options) {
  if (command.find_first_not_of(" \t") == std::string::npos) {
    throw InputError("--agent", "cmd:",
                     "empty command; write e.g. --agent \"cmd:python3 "
                     "examples/python_planner/planner.py\"");
  }
  try {
    return std::make_unique<ProcessPlanner>(command, options);
  } catch (const std::exception& error) {
    throw InputError("--agent", "cmd:" + command,
                     std::string("the agent command did not start: ") + error.what() +
                         ". Check that the command runs from this directory and that it "
                         "speaks " +
                         kProtocolDoc +
                         " (a Python planner: use agents/python/loopbench_client.py)");
  }
}

}  // namespace loopbench::agents
