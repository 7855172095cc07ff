# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Test planner for the process protocol. argv[1] picks the behaviour:
  echo      steer = first camera's pixel (0,0) blue / 255 - 0.5, throttle = tick / 1000,
            brake = 1 if it saw the global plan on this route's first step else 0
  traj      a straight 5 m/s trajectory
  cameras   like echo, asking for two small cameras
  hang      hangs on step 3          crash     raises on step 3
  exit      exits on step 3          nan       returns NaN steer on step 3
  garbage   writes a non-protocol frame on step 3
  silent    never answers the hello  oldproto  answers the hello with protocol 99
"""
import os
import struct
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "agents", "python"))
import loopbench_client as lb  # noqa: E402

MODE = sys.argv[1] if len(sys.argv) > 1 else "echo"


class Echo(lb.Planner):
    name = "echo"

    def sensors(self):
        if MODE == "cameras":
            return [dict(id="A", width=8, height=4, fov=70.0), dict(id="B", width=4, height=2)]
        return []

    def reset(self, seed):
        self.steps = 0
        self.first = True

    def step(self, obs):
        self.steps += 1
        if self.steps == 3:
            if MODE == "hang":
                time.sleep(3600)
            if MODE == "crash":
                raise RuntimeError("deliberate crash")
            if MODE == "exit":
                os._exit(3)
            if MODE == "nan":
                return lb.Control(steer=float("nan"))
            if MODE == "garbage":
                os.write(int(os.environ["LOOPBENCH_AGENT_FD"]), struct.pack("<I", 5) + b"{oops")
                time.sleep(3600)
        if MODE == "traj":
            return lb.Trajectory([(0.0, 2.5 * (i + 1)) for i in range(6)])
        steer = 0.0
        if obs.cameras:
            last = obs.cameras[list(obs.cameras)[-1]]
            steer = float(last[0, 0, 0]) / 255.0 - 0.5
        saw_plan = self.first and obs.global_plan is not None and len(obs.global_plan) > 1
        self.first = False
        return lb.Control(steer=steer, throttle=obs.tick / 1000.0, brake=1.0 if saw_plan else 0.0)


if MODE == "silent":
    time.sleep(3600)
if MODE == "oldproto":
    fd = int(os.environ["LOOPBENCH_AGENT_FD"])
    body = b'{"type":"hello","protocol":99}'
    os.read(fd, 4096)
    os.write(fd, struct.pack("<I", len(body)) + body)
    time.sleep(3600)
lb.run(Echo())
