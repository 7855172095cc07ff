// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <string>

#include "loopbench/agents/planner.h"

namespace loopbench::agents {

/// Limits for a planner running as an external process (docs/planner_protocol.md).
struct ProcessPlannerOptions {
  /// s allowed for the start-up handshake and for each reset (model loading happens there).
  double setup_timeout{120.0};
  /// s allowed per step. A planner that takes longer is killed, its route ends as "Failed -
  /// Agent crashed", and the process is started again for the next route. The wall clock is
  /// read only to enforce these limits; it never affects results of a planner within them.
  double step_timeout{60.0};
};

/// The options MakePlanner uses for `cmd:` agents: the defaults, overridden by the
/// environment variables LOOPBENCH_AGENT_SETUP_TIMEOUT and LOOPBENCH_AGENT_STEP_TIMEOUT (s).
ProcessPlannerOptions ProcessPlannerOptionsFromEnvironment();

/// Starts `command` with /bin/sh -c, does the protocol's hello handshake and returns the
/// planner speaking to it. The process gets the protocol socket as fd 3 and the image shared
/// memory as fd 4 (LOOPBENCH_AGENT_FD, LOOPBENCH_SHM_FD); its stdout goes to our stderr. The
/// planner's ImageBuffers() are its slots of that memory, so a harness that renders into them
/// hands images over with no copy; images that come with pixels are copied in.
/// @throws InputError when the command does not start, exits, is silent past the set-up
/// timeout or answers with something that is not the protocol.
std::unique_ptr<Planner> MakeProcessPlanner(const std::string& command,
                                            const ProcessPlannerOptions& options = {});

/// The `debug` field of the last step reply of a planner MakeProcessPlanner made (a string as
/// sent, other JSON as text; "" when the reply had none, or `planner` is not such a planner).
/// loopbench records nothing of it: it is for tests and for looking inside a planner.
std::string ProcessPlannerDebug(const Planner& planner);

}  // namespace loopbench::agents
