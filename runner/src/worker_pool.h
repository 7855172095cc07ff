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

/// What a worker is running, as the job marks it (MarkWorkerPhase) for the parent to read
/// when the worker dies.
enum class WorkerPhase : int {
  kHarness = 0,       ///< loopbench's own code: the simulation, the criteria, the files.
  kPlannerSetUp = 1,  ///< The planner's sensors() or Reset().
  kPlannerStep = 2,   ///< The planner's Step().
};

/// How a worker ended, as the parent saw it.
struct WorkerEnd {
  enum class Kind {
    kFinished,      ///< Exit code 0: the job ran to its end and wrote its result.
    kCrashed,       ///< Killed by a signal, or a non-zero exit code other than kOutputError.
    kTimedOut,      ///< Still running at its wall-clock limit; killed with SIGKILL.
    kOutputError,   ///< Exit code kWorkerOutputError: it could not write its files.
    kStepTimedOut,  ///< One planner step outlasted the step limit; killed with SIGKILL.
  };
  Kind kind{Kind::kFinished};
  std::string message;  ///< The job's message, or why the worker died (signal name, code).
  WorkerPhase phase{WorkerPhase::kHarness};  ///< The phase the worker was in when it ended.
  long long tick{-1};                        ///< The tick of that phase (-1 when none).
};

/// The exit code a worker uses when it cannot write its output (disk full, no permission).
inline constexpr int kWorkerOutputError = 3;

/// Runs `job(id)` for every id of `jobs`, each in a child forked from this process, at most
/// `workers` at once and in the order given. `done(id, end)` runs in this process as each child
/// ends, in completion order. A child still running `timeout_s` after its start is killed, and
/// so is one whose job has been in WorkerPhase::kPlannerStep for more than `step_timeout_s`
/// (0: no step limit). Children die with this process (PR_SET_PDEATHSIG). If `done` throws,
/// the running children are killed and reaped before the exception leaves. This process must
/// be single-threaded.
void RunInWorkers(const std::vector<std::size_t>& jobs, int workers, double timeout_s,
                  const std::function<WorkerReply(std::size_t)>& job,
                  const std::function<void(std::size_t, const WorkerEnd&)>& done,
                  double step_timeout_s = 0.0);

/// Inside a worker's job: what it runs from now on, and the tick (-1 when none). Lock-free
/// stores into memory shared with the parent, so a crash cannot lose them. A no-op outside a
/// worker.
void MarkWorkerPhase(WorkerPhase phase, long long tick = -1);

}  // namespace loopbench::runner
