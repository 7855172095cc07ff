# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Test planner: asks for Bench2Drive's six cameras (PLANNER_CAMERA_SIZE=WxH, default
1600x900) and answers every step with a gentle throttle and, in the reply's debug field, one
"ID:CRC32:BYTES" word per camera, in the order the step listed them, of the pixels it read from
the shared memory. PLANNER_READ=pixel reads only pixel (0, 0) of each camera instead (for
bench/process_planner_bench.cc: the transport's cost, not the checksum's). PLANNER_FAIL=exit|hang|
garbage misbehaves on step 2 of a route reset with seed 0: exits with status 3, never answers,
or sends a frame that is not JSON."""
import os
import struct
import sys
import time
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "agents", "python"))
import loopbench_client as lb  # noqa: E402

WIDTH, HEIGHT = (int(v) for v in os.environ.get("PLANNER_CAMERA_SIZE", "1600x900").split("x"))
PIXEL_ONLY = os.environ.get("PLANNER_READ") == "pixel"
FAIL = os.environ.get("PLANNER_FAIL", "")


class Checksums(lb.Planner):
    name = "image-checksums"

    def sensors(self):
        return [dict(camera, width=WIDTH, height=HEIGHT) for camera in lb.BENCH2DRIVE_RIG]

    def reset(self, seed):
        self.steps = 0
        self.fail = FAIL if seed == 0 else ""

    def step(self, obs):
        self.steps += 1
        if self.fail and self.steps == 2:
            if self.fail == "exit":
                os._exit(3)
            if self.fail == "hang":
                time.sleep(3600)
            if self.fail == "garbage":
                os.write(int(os.environ["LOOPBENCH_AGENT_FD"]), struct.pack("<I", 5) + b"{oops")
                time.sleep(3600)
        if PIXEL_ONLY:
            touched = sum(int(image[0, 0, 0]) for image in obs.cameras.values())
            return lb.Control(throttle=0.5 if touched > 0 else 0.4)
        words = []
        for camera in obs.raw.get("cameras", []):
            image = obs.cameras[camera["id"]]
            words.append("%s:%d:%d" % (camera["id"], zlib.crc32(image), image.nbytes))
        return lb.Control(throttle=0.3, debug=" ".join(words))


lb.run(Checksums())
