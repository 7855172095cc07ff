#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Example external planner: follows the route's global plan with a trajectory.

Run it:  build/bin/loopbench run --agent "cmd:python3 examples/python_planner/planner.py"

It reads only what every Bench2Drive agent gets (ego state, speedometer, the downsampled global
plan, the target point and command), so it is not privileged. Each step it projects the ego on
the plan's polyline and lays 6 waypoints along it, 0.5 s apart at a speed that is lower at turn
commands; loopbench turns them into a control with Bench2Drive's PID controller. It ignores
other road users: a template for your own network, not a good driver.

Options (environment): PLANNER_CAMERAS=1 asks for CAM_FRONT (PLANNER_CAMERA_SIZE=WxH, default
1600x900) and reports the mean brightness of each frame on stderr and the darkest and
brightest pixel values in the reply's debug field (shows the shared-memory image path);
PLANNER_FAIL=crash|hang|nan|exit makes it misbehave on step 20 (used by the isolation tests).
"""

import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "agents", "python"))
import loopbench_client as lb  # noqa: E402


def to_ego(points_xy, ego):
    """World points (n, 2) to Bench2DriveZoo's ego frame: x right, y forward."""
    c, s = math.cos(ego["heading"]), math.sin(ego["heading"])
    d = points_xy - np.array([ego["x"], ego["y"]])
    forward = d[:, 0] * c + d[:, 1] * s
    left = -d[:, 0] * s + d[:, 1] * c
    return np.stack([-left, forward], axis=1)


class RouteFollower(lb.Planner):
    name = "example-python-route-follower"

    def __init__(self):
        self.cameras = os.environ.get("PLANNER_CAMERAS") == "1"
        self.camera_size = [int(v) for v in
                            os.environ.get("PLANNER_CAMERA_SIZE", "1600x900").split("x")]
        self.fail = os.environ.get("PLANNER_FAIL", "")
        self.steps = 0

    def sensors(self):
        if not self.cameras:
            return []
        width, height = self.camera_size
        return [dict(lb.BENCH2DRIVE_RIG[0], width=width, height=height)]

    def reset(self, seed):
        self.steps = 0
        self.rng = np.random.default_rng(seed)

    def step(self, obs):
        self.steps += 1
        if self.steps == 20 and self.fail:
            if self.fail == "crash":
                raise RuntimeError("deliberate failure at step 20")
            if self.fail == "hang":
                time.sleep(3600)
            if self.fail == "nan":
                return lb.Control(steer=float("nan"), throttle=0.5)
            if self.fail == "exit":
                os._exit(3)
        debug = None
        if self.cameras and "CAM_FRONT" in obs.cameras:
            image = obs.cameras["CAM_FRONT"]
            colour = image[:, :, :3]
            print("tick %d CAM_FRONT %dx%d mean %.1f" % (obs.tick, image.shape[1], image.shape[0],
                  float(colour[::50, ::50].mean())), file=sys.stderr)
            debug = "CAM_FRONT %d %d" % (int(colour.min()), int(colour.max()))

        plan = obs.global_plan[:, :2]
        ego_xy = np.array([obs.ego["x"], obs.ego["y"]])
        # Densify the plan to 1 m so that the projection and the lay-out are simple.
        dense = [plan[0]]
        for a, b in zip(plan[:-1], plan[1:]):
            n = max(int(np.linalg.norm(b - a)), 1)
            dense.extend(a + (b - a) * (k / n) for k in range(1, n + 1))
        dense = np.array(dense)
        nearest = int(np.argmin(np.linalg.norm(dense - ego_xy, axis=1)))
        turning = obs.command in (lb.LEFT, lb.RIGHT)
        remaining = len(dense) - 1 - nearest
        speed = 4.0 if turning else 7.0
        speed = min(speed, max(remaining * 0.5, 1.0))  # ease into the route's end
        step_m = speed * 0.5
        waypoints = []
        for i in range(1, 7):
            index = min(nearest + int(round(i * step_m)), len(dense) - 1)
            waypoints.append(dense[index])
        waypoints = to_ego(np.array(waypoints), obs.ego)
        # Keep the points 0.5 s apart even where the plan ends.
        if np.linalg.norm(waypoints[-1] - waypoints[0]) < 0.5:
            waypoints = np.array([[0.0, 0.1 * (i + 1)] for i in range(6)])
        return lb.Trajectory(waypoints, debug=debug)


if __name__ == "__main__":
    lb.run(RouteFollower())
