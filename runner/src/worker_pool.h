// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Worker processes: one forked child per job, at most N at once, each with a wall-clock limit.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace loopbench::runner {

/// What a job returns from inside its worker: the worker's exit code and a message for the
/// parent (sent through a pipe).
struct WorkerReply {
  int exit_code{0};
  std::string message;
};

/// How a worker ended, as the parent saw it.
struct WorkerEnd {
  enum class Kind {
    kFinished,     ///< Exit code 0: the job ran to its end and wrote its result.
    kCrashed,      ///< Killed by a signal, or a non-zero exit code other than kOutputError.
    kTimedOut,     ///< Still running at its wall-clock limit; killed with SIGKILL.
    kOutputError,  ///< Exit code kWorkerOutputError: it could not write its files.
  };
  Kind kind{Kind::kFinished};
  std::string message;  ///< The job's message, or why the worker died (signal name, code).
};

/// The exit code a worker uses when it cannot write its output (disk full, no permission).
inline constexpr int kWorkerOutputError = 3;

/// Runs `job(id)` for every id of `jobs`, each in a child forked from this process, at most
/// `workers` at once and in the order given. `done(id, end)` runs in this process as each child
/// ends, in completion order. A child still running `timeout_s` after its start is killed.
/// Children die with this process (PR_SET_PDEATHSIG). If `done` throws, the running children
/// are killed and reaped before the exception leaves. This process must be single-threaded.
void RunInWorkers(const std::vector<std::size_t>& jobs, int workers, double timeout_s,
                  const std::function<WorkerReply(std::size_t)>& job,
                  const std::function<void(std::size_t, const WorkerEnd&)>& done);

}  // namespace loopbench::runner
