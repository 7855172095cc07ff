// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Fork without exec: the parent has loaded every net and planned every route, and the child
// inherits them copy-on-write. The parent never starts SUMO (libsumo allows one simulation per
// process and keeps process-wide state), so every child starts from an untouched libsumo, and
// one route per child means nothing carries over from route to route, whichever worker ran what.
#include "worker_pool.h"

#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include "loopbench/common/error.h"

namespace loopbench::runner {

namespace {

using Clock = std::chrono::steady_clock;

/// A worker's phase, in an anonymous shared mapping its parent reads. steady_clock is the
/// system-wide CLOCK_MONOTONIC, so the child's stamps compare with the parent's clock.
struct SharedPhase {
  std::atomic<int> phase{0};
  std::atomic<long long> tick{-1};
  std::atomic<std::int64_t> since_ns{0};  ///< steady_clock ticks when the phase began.
};
static_assert(std::atomic<long long>::is_always_lock_free &&
                  std::atomic<std::int64_t>::is_always_lock_free,
              "the phase must be readable after the child died mid-store");

/// The worker's own slot (null outside a worker).
SharedPhase* g_worker_phase = nullptr;

/// One SharedPhase in memory shared with the children forked after it; unmapped at the end.
struct PhaseMapping {
  SharedPhase* phase{nullptr};
  PhaseMapping() {
    void* memory = mmap(nullptr, sizeof(SharedPhase), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED)
      throw std::runtime_error("mmap: " + std::string(std::strerror(errno)));
    phase = new (memory) SharedPhase();
  }
  ~PhaseMapping() {
    if (phase != nullptr) munmap(phase, sizeof(SharedPhase));
  }
  PhaseMapping(PhaseMapping&& other) noexcept : phase(other.phase) { other.phase = nullptr; }
  PhaseMapping& operator=(PhaseMapping&& other) noexcept {
    std::swap(phase, other.phase);
    return *this;
  }
  PhaseMapping(const PhaseMapping&) = delete;
  PhaseMapping& operator=(const PhaseMapping&) = delete;
};

struct Running {
  std::size_t id{0};
  pid_t pid{-1};
  int fd{-1};  ///< Read end of the child's pipe; EOF when the child exits.
  Clock::time_point deadline;
  std::string message;
  PhaseMapping shared;
};

/// The phase and tick a worker last marked.
WorkerEnd WithPhase(WorkerEnd end, const SharedPhase& shared) {
  end.phase = static_cast<WorkerPhase>(shared.phase.load());
  end.tick = shared.tick.load();
  return end;
}

void WriteAll(int fd, const std::string& text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return;
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

/// Runs in the child: the job, its message into the pipe, then _exit, so that none of the
/// parent's atexit handlers or static destructors (a test framework, say) run twice.
[[noreturn]] void RunChild(std::size_t id, int fd, pid_t parent, SharedPhase* shared,
                           const std::function<WorkerReply(std::size_t)>& job) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  g_worker_phase = shared;
  if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
  WorkerReply reply;
  try {
    reply = job(id);
  } catch (const InputError& error) {
    reply = {kWorkerOutputError, error.what()};
  } catch (const std::exception& error) {
    reply = {1, std::string("worker error: ") + error.what()};
  } catch (...) {
    reply = {1, "worker error: unknown exception"};
  }
  WriteAll(fd, reply.message);
  close(fd);
  std::fflush(nullptr);
  _exit(reply.exit_code);
}

std::string DescribeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    const char* name = sigabbrev_np(signal);
    std::string text = "worker killed by signal SIG" + std::string(name ? name : "?") + " (" +
                       std::to_string(signal) + ")";
    if (signal == SIGKILL) text += ": out of memory, or killed from outside";
    return text;
  }
  return "worker exited with code " + std::to_string(WEXITSTATUS(status));
}

pid_t WaitFor(pid_t pid, int* status) {
  pid_t result = 0;
  do {
    result = waitpid(pid, status, 0);
  } while (result < 0 && errno == EINTR);
  return result;
}

/// Kills and reaps every child still running, whatever way RunInWorkers leaves.
struct ReapGuard {
  std::vector<Running>* running;
  ~ReapGuard() {
    for (Running& worker : *running) {
      kill(worker.pid, SIGKILL);
      int status = 0;
      WaitFor(worker.pid, &status);
      close(worker.fd);
    }
    running->clear();
  }
};

}  // namespace

void MarkWorkerPhase(WorkerPhase phase, long long tick) {
  if (g_worker_phase == nullptr) return;
  g_worker_phase->since_ns.store(Clock::now().time_since_epoch().count());
  g_worker_phase->tick.store(tick);
  g_worker_phase->phase.store(static_cast<int>(phase));
}

void RunInWorkers(const std::vector<std::size_t>& jobs, int workers, double timeout_s,
                  const std::function<WorkerReply(std::size_t)>& job,
                  const std::function<void(std::size_t, const WorkerEnd&)>& done,
                  double step_timeout_s) {
  LOOPBENCH_DEMAND(workers >= 1);
  std::vector<Running> running;
  const ReapGuard guard{&running};
  const auto limit = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(timeout_s > 0.0 ? timeout_s : 1.0e9));
  const bool step_limited = step_timeout_s > 0.0;
  const auto step_limit = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(step_limited ? step_timeout_s : 1.0e9));
  // How often the parent looks at the children's steps: a step is killed at most this late.
  const auto step_poll = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
      std::clamp(step_limited ? step_timeout_s / 8.0 : 60.0, 0.005, 0.25)));
  std::size_t next = 0;

  const auto finish = [&](std::size_t slot, const WorkerEnd& end) {
    const std::size_t id = running[slot].id;
    close(running[slot].fd);
    running.erase(running.begin() + static_cast<std::ptrdiff_t>(slot));
    done(id, end);
  };

  while (next < jobs.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < workers && next < jobs.size()) {
      int fds[2];
      if (pipe(fds) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
      // Flushed so that the child does not print the parent's buffered output again.
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);
      PhaseMapping shared;
      const pid_t parent = getpid();
      const pid_t pid = fork();
      if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
      }
      if (pid == 0) {
        close(fds[0]);
        for (const Running& other : running) close(other.fd);
        RunChild(jobs[next], fds[1], parent, shared.phase, job);
      }
      close(fds[1]);  // so that the child's exit is EOF here
      running.push_back({jobs[next], pid, fds[0], Clock::now() + limit, {}, std::move(shared)});
      ++next;
    }

    std::vector<pollfd> polled;
    Clock::time_point nearest = running.front().deadline;
    for (const Running& worker : running) {
      polled.push_back({worker.fd, POLLIN, 0});
      nearest = std::min(nearest, worker.deadline);
    }
    if (step_limited) nearest = std::min(nearest, Clock::now() + step_poll);
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(nearest - Clock::now());
    const int wait_ms = static_cast<int>(std::clamp<std::int64_t>(wait.count() + 1, 0, 60'000));
    const int ready = poll(polled.data(), polled.size(), wait_ms);
    if (ready < 0 && errno != EINTR) {
      throw std::runtime_error("poll: " + std::string(std::strerror(errno)));
    }

    // Back to front, so that erasing a finished worker keeps the other indices valid.
    for (std::size_t slot = running.size(); slot-- > 0;) {
      Running& worker = running[slot];
      if (polled[slot].revents != 0) {
        char buffer[4096];
        const ssize_t count = read(worker.fd, buffer, sizeof buffer);
        if (count > 0) {
          worker.message.append(buffer, static_cast<std::size_t>(count));
          continue;
        }
        if (count < 0 && errno == EINTR) continue;
        int status = 0;
        WaitFor(worker.pid, &status);
        WorkerEnd end;
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
          end = {WorkerEnd::Kind::kFinished, worker.message};
        } else if (WIFEXITED(status) && WEXITSTATUS(status) == kWorkerOutputError) {
          end = {WorkerEnd::Kind::kOutputError, worker.message};
        } else {
          std::string reason = DescribeStatus(status);
          if (!worker.message.empty()) reason += ": " + worker.message;
          end = {WorkerEnd::Kind::kCrashed, reason};
        }
        finish(slot, WithPhase(end, *worker.shared.phase));
      } else if (Clock::now() >= worker.deadline) {
        kill(worker.pid, SIGKILL);
        int status = 0;
        WaitFor(worker.pid, &status);
        char text[128];
        std::snprintf(text, sizeof text, "the route exceeded its wall-clock limit of %g s",
                      timeout_s);
        finish(slot, WithPhase({WorkerEnd::Kind::kTimedOut, text}, *worker.shared.phase));
      } else if (step_limited &&
                 worker.shared.phase->phase.load() == static_cast<int>(WorkerPhase::kPlannerStep)) {
        const Clock::time_point since(Clock::duration(worker.shared.phase->since_ns.load()));
        if (Clock::now() - since <= step_limit) continue;
        kill(worker.pid, SIGKILL);
        int status = 0;
        WaitFor(worker.pid, &status);
        const WorkerEnd end = WithPhase({WorkerEnd::Kind::kStepTimedOut, ""}, *worker.shared.phase);
        char text[160];
        std::snprintf(text, sizeof text,
                      "the planner's step at tick %lld exceeded its limit of %g s "
                      "(LOOPBENCH_AGENT_STEP_TIMEOUT)",
                      end.tick, step_timeout_s);
        WorkerEnd timed_out = end;
        timed_out.message = text;
        finish(slot, timed_out);
      }
    }
  }
}

}  // namespace loopbench::runner
