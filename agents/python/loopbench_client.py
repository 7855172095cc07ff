# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""loopbench planner client: run a Python planner under `loopbench run --agent "cmd:..."`.

Needs only Python 3 and numpy (Debian's python3, python3-numpy). The protocol it speaks is
docs/planner_protocol.md; this file is its reference implementation.

    import loopbench_client as lb

    class MyPlanner(lb.Planner):
        name = "my-planner"
        def sensors(self):
            return [lb.BENCH2DRIVE_RIG[0]]          # CAM_FRONT
        def reset(self, seed):
            self.rng = np.random.default_rng(seed)
        def step(self, obs):
            image = obs.cameras["CAM_FRONT"]         # (900, 1600, 4) uint8 BGRA, no copy
            return lb.Trajectory([(0.0, 2.0 * (i + 1)) for i in range(6)])

    if __name__ == "__main__":
        lb.run(MyPlanner())

Anything the planner prints goes to loopbench's stderr (its stdout is redirected), so print()
is safe. An exception in reset() or step() ends that route with its message and the planner
carries on with the next one.
"""

import json
import math
import mmap
import os
import socket
import struct
import sys
import traceback

import numpy as np

PROTOCOL_VERSION = 1

# CARLA RoadOption values (the "command" field).
VOID, LEFT, RIGHT, STRAIGHT, LANEFOLLOW, CHANGELANELEFT, CHANGELANERIGHT = -1, 1, 2, 3, 4, 5, 6

# Bench2Drive's six-camera rig (CARLA vehicle frame: x forward, y right, z up; m, degrees).
BENCH2DRIVE_RIG = [
    dict(id="CAM_FRONT", x=0.80, y=0.0, z=1.60, roll=0.0, pitch=0.0, yaw=0.0,
         width=1600, height=900, fov=70.0),
    dict(id="CAM_FRONT_LEFT", x=0.27, y=-0.55, z=1.60, roll=0.0, pitch=0.0, yaw=-55.0,
         width=1600, height=900, fov=70.0),
    dict(id="CAM_FRONT_RIGHT", x=0.27, y=0.55, z=1.60, roll=0.0, pitch=0.0, yaw=55.0,
         width=1600, height=900, fov=70.0),
    dict(id="CAM_BACK", x=-2.0, y=0.0, z=1.60, roll=0.0, pitch=0.0, yaw=180.0,
         width=1600, height=900, fov=110.0),
    dict(id="CAM_BACK_LEFT", x=-0.32, y=-0.55, z=1.60, roll=0.0, pitch=0.0, yaw=-110.0,
         width=1600, height=900, fov=70.0),
    dict(id="CAM_BACK_RIGHT", x=-0.32, y=0.55, z=1.60, roll=0.0, pitch=0.0, yaw=110.0,
         width=1600, height=900, fov=70.0),
]


def _with_debug(message, debug):
    if debug is not None:
        message["debug"] = debug
    return message


class Control:
    """CARLA's VehicleControl: steer [-1, 1] (positive right), throttle and brake [0, 1].
    `debug`: optional JSON-able value sent along (the protocol's "debug" field); loopbench
    records nothing of it."""

    def __init__(self, steer=0.0, throttle=0.0, brake=0.0, hand_brake=False, reverse=False,
                 debug=None):
        self.steer, self.throttle, self.brake = steer, throttle, brake
        self.hand_brake, self.reverse = hand_brake, reverse
        self.debug = debug

    def to_message(self):
        return _with_debug({"type": "control", "steer": float(self.steer),
                            "throttle": float(self.throttle), "brake": float(self.brake),
                            "hand_brake": bool(self.hand_brake),
                            "reverse": bool(self.reverse)}, self.debug)


class Trajectory:
    """Ego-frame waypoints (x right, y forward, metres), 0.5 s apart, the first 0.5 s ahead.
    loopbench turns them into a control with Bench2DriveZoo's PID controller."""

    def __init__(self, waypoints, spacing=0.5, debug=None):
        self.waypoints = np.asarray(waypoints, dtype=np.float64).reshape(-1, 2)
        self.spacing = spacing
        self.debug = debug

    def to_message(self):
        return _with_debug({"type": "trajectory", "waypoints": self.waypoints.tolist(),
                            "spacing": float(self.spacing)}, self.debug)


class Observation:
    """One tick. Fields as in docs/planner_protocol.md ("step"), plus:
    cameras: dict id -> numpy uint8 array (height, width, 4), BGRA, a view of shared memory
             valid until step() returns (copy it to keep it);
    camera_info: dict id -> dict(intrinsics=3x3, extrinsics=4x4 numpy arrays);
    global_plan: numpy array (n, 6) [x, y, heading, road_option, in_junction, speed_limit],
                 kept from the route's first step; dense_route likewise (privileged only)."""

    def __init__(self, message, cameras, camera_info, global_plan, dense_route):
        self.raw = message
        self.tick = message["tick"]
        self.time = message["time"]
        self.ego = message["ego"]
        self.speed = message["speed"]
        self.imu = message["imu"]
        self.gnss = message["gnss"]
        self.target_point = message["target_point"]
        self.target_point_ego = message["target_point_ego"]
        self.command = message["command"]
        self.command_index = message["command_index"]
        self.cameras = cameras
        self.camera_info = camera_info
        self.global_plan = global_plan
        self.dense_route = dense_route
        self.actors = message.get("actors")
        self.stop_lines = message.get("stop_lines")


class Planner:
    """Subclass and override. `privileged` = True asks for the object list, stop lines and the
    dense route (the results then mark the run as privileged)."""

    name = "python-planner"
    privileged = False

    def sensors(self):
        """Camera specs (dicts as in BENCH2DRIVE_RIG) in the order you want them."""
        return []

    def reset(self, seed):
        """Before each route. `seed` is the only randomness you may use."""

    def step(self, observation):
        """Return a Control or a Trajectory."""
        raise NotImplementedError


class ProtocolError(Exception):
    pass


class _Connection:
    def __init__(self, fd):
        self.sock = socket.socket(fileno=fd)

    def _recv_exact(self, n):
        buf = bytearray(n)
        view = memoryview(buf)
        got = 0
        while got < n:
            k = self.sock.recv_into(view[got:], n - got)
            if k == 0:
                raise EOFError("loopbench closed the connection")
            got += k
        return buf

    def receive(self):
        (length,) = struct.unpack("<I", self._recv_exact(4))
        return json.loads(self._recv_exact(length))

    def send(self, message):
        body = json.dumps(message, allow_nan=False, separators=(",", ":")).encode("utf-8")
        self.sock.sendall(struct.pack("<I", len(body)) + body)


class _SharedImages:
    def __init__(self, fd):
        self.fd = fd
        self.map = None
        self.size = 0

    def view(self, size):
        if self.map is None or size != self.size:
            if self.map is not None:
                try:
                    self.map.close()
                except BufferError:  # the planner still holds an image: let it go later
                    pass
            self.map = mmap.mmap(self.fd, size, mmap.MAP_SHARED, mmap.PROT_READ)
            self.size = size
        return self.map


def _finite(message):
    for key in ("steer", "throttle", "brake"):
        if key in message and not math.isfinite(message[key]):
            return False
    if "waypoints" in message:
        return all(math.isfinite(v) for p in message["waypoints"] for v in p)
    return True


def run(planner):
    """Serves `planner` until loopbench says close. Call from your script's main."""
    try:
        fd = int(os.environ["LOOPBENCH_AGENT_FD"])
    except (KeyError, ValueError):
        sys.exit("loopbench_client: LOOPBENCH_AGENT_FD is not set; run this planner through "
                 "loopbench: loopbench run --agent \"cmd:python3 " + sys.argv[0] + "\"")
    shm_fd = int(os.environ.get("LOOPBENCH_SHM_FD", "4"))
    connection = _Connection(fd)
    images = _SharedImages(shm_fd)
    global_plan = None
    dense_route = None
    while True:
        try:
            message = connection.receive()
        except EOFError:
            return
        kind = message.get("type")
        if kind == "hello":
            if message.get("protocol") != PROTOCOL_VERSION:
                connection.send({"type": "error", "message": "client speaks protocol %d, "
                                 "loopbench %s" % (PROTOCOL_VERSION, message.get("protocol"))})
                return
            try:
                cameras = [dict(c) for c in planner.sensors()]
            except Exception as error:  # noqa: BLE001 (reported to loopbench)
                connection.send({"type": "error", "message": "sensors(): %r" % error})
                continue
            connection.send({"type": "hello", "protocol": PROTOCOL_VERSION,
                             "name": planner.name, "privileged": bool(planner.privileged),
                             "cameras": cameras})
        elif kind == "reset":
            global_plan = None
            dense_route = None
            try:
                planner.reset(message["seed"])
                connection.send({"type": "ready"})
            except Exception:  # noqa: BLE001
                connection.send({"type": "error", "message": traceback.format_exc(limit=5)})
        elif kind == "step":
            if "global_plan" in message:
                global_plan = np.asarray(message["global_plan"], dtype=np.float64).reshape(-1, 6)
            if "dense_route" in message:
                dense_route = np.asarray(message["dense_route"], dtype=np.float64).reshape(-1, 6)
            cameras = {}
            camera_info = {}
            if message.get("cameras"):
                buffer = images.view(message["shm_size"])
                for c in message["cameras"]:
                    array = np.frombuffer(buffer, dtype=np.uint8, count=c["bytes"],
                                          offset=c["offset"])
                    cameras[c["id"]] = array.reshape(c["height"], c["width"], 4)
                    camera_info[c["id"]] = {
                        "intrinsics": np.asarray(c["intrinsics"]).reshape(3, 3),
                        "extrinsics": np.asarray(c["extrinsics"]).reshape(4, 4)}
            observation = Observation(message, cameras, camera_info, global_plan, dense_route)
            try:
                action = planner.step(observation)
                reply = action.to_message()
                if not _finite(reply):
                    reply = {"type": "error",
                             "message": "the planner returned a non-finite value: %r" % reply}
            except Exception:  # noqa: BLE001
                reply = {"type": "error", "message": traceback.format_exc(limit=5)}
            del cameras, observation  # release the views of shared memory
            connection.send(reply)
        elif kind == "close":
            return
        else:
            connection.send({"type": "error", "message": "unknown message type %r" % kind})
