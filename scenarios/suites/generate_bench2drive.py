#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Writes the bench2drive220 and dev10 suites on the built-in towns.

44 Bench2Drive types x 5 routes. Each route is one readable file under bench2drive220/ that
`extends` its type (scenarios/types/<Type>.yaml) and says its town, keypoints (net frame),
weather, trigger and parameters (drawn from Bench2Drive's ranges, catalogue section 2, with a
fixed seed). Geometry comes from routes/towns/README.md. Run from anywhere; rewrites the files:

    python3 scenarios/suites/generate_bench2drive.py
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "bench2drive220")

# Bench2Drive's 23 weather ids (leaderboard/data/weather.xml).
WEATHERS = [0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 18, 19, 20, 21, 22, 23, 25, 26]

# Dev10 (drivetransformer_bench2drive_dev10.xml): one route of each of these types.
DEV10 = ["ParkingExit", "ParkingCrossingPedestrian", "StaticCutIn", "HazardAtSideLane",
         "YieldToEmergencyVehicle", "ConstructionObstacleTwoWays", "NonSignalizedJunctionLeftTurn",
         "BlockedIntersection", "SequentialLaneChange", "SignalizedJunctionLeftTurnEnterFlow"]

HEADINGS = {"N": (0, 1), "S": (0, -1), "E": (1, 0), "W": (-1, 0)}


def right_of(h):
    return (h[1], -h[0])


def turn(h, t):
    if t == "L":
        return (-h[1], h[0])
    if t == "R":
        return (h[1], -h[0])
    return h


def junction_route(centre, heading, t, offset_in, offset_out, before, after):
    """Keypoints approaching `centre` heading `heading`, turning t (L, R, S)."""
    h = HEADINGS[heading]
    r = right_of(h)
    start = (centre[0] - h[0] * before + r[0] * offset_in, centre[1] - h[1] * before + r[1] * offset_in)
    h2 = turn(h, t)
    r2 = right_of(h2)
    end = (centre[0] + h2[0] * after + r2[0] * offset_out, centre[1] + h2[1] * after + r2[1] * offset_out)
    return [start, end]


def straight(start, heading, length, offset):
    h = HEADINGS[heading]
    r = right_of(h)
    a = (start[0] + r[0] * offset, start[1] + r[1] * offset)
    return [a, (a[0] + h[0] * length, a[1] + h[1] * length)]


# Junctions: (town, centre, arms it has as approach headings, offsets of the right/left lane,
# signalised). An approach heading "N" means driving north into the junction.
SIGNALISED = [
    ("town01_grid", (200, 200), "NSEW", (5.25, 1.75)),
    ("town08_dos_wide", (0, 0), "NSEW", (10.0, 2.0)),
    ("town08_dos_wide", (400, 0), "NSEW", (10.0, 2.0)),
    ("town08_dos_wide", (0, 400), "NSEW", (10.0, 2.0)),
    ("town08_dos_wide", (400, 400), "NSEW", (10.0, 2.0)),
]
UNSIGNALISED = [  # four-way stops and priority junctions with one lane each way
    ("town02_stop_signs", (150, 150), "NSEW", (1.75, 1.75)),
    ("town02_stop_signs", (300, 150), "NSEW", (1.75, 1.75)),
]
T_JUNCTIONS = [  # (town, centre, approach heading, allowed turns, lane offsets)
    ("town01_grid", (200, 0), "S", "LR", (5.25, 1.75)),   # stem from the north
    ("town01_grid", (0, 200), "W", "LR", (5.25, 1.75)),   # stem from the east
    ("town01_grid", (400, 200), "E", "LR", (5.25, 1.75)),  # stem from the west
    ("town02_stop_signs", (150, 0), "S", "LR", (1.75, 1.75)),   # stop sign
    ("town02_stop_signs", (300, 0), "S", "LR", (1.75, 1.75)),   # stop sign
    ("town02_stop_signs", (150, 300), "N", "LR", (1.75, 1.75)),
]
# Straight stretches: (town, start on the road line, heading, length available, lane offsets
# from the road line for lanes right to left).
STRAIGHTS_MULTI = [
    ("town01_grid", (200, 20), "N", 165, (5.25, 1.75)),
    ("town01_grid", (20, 200), "E", 165, (5.25, 1.75)),
    ("town08_dos_wide", (-380, 0), "E", 350, (10.0, 6.0, 2.0)),
    ("town08_dos_wide", (0, -380), "N", 350, (10.0, 6.0, 2.0)),
    ("town04_arterial", (220, 0), "E", 165, (5.25, 1.75)),
]
STRAIGHTS_TWO_WAY = [
    ("town06_rural", (20, 0), "E", 460, (1.5,)),
    ("town06_rural", (480, 0), "W", 460, (1.5,)),
]


def kp(points):
    return "[" + ", ".join("[%g, %g]" % (round(x, 2), round(y, 2)) for x, y in points) + "]"


class Writer:
    def __init__(self):
        self.random = random.Random(2026)
        self.weather = 0
        self.routes = []

    def next_weather(self):
        w = WEATHERS[self.weather % len(WEATHERS)]
        self.weather += 7  # spread the weathers over types
        return w

    def u(self, a, b, digits=0):
        v = self.random.uniform(a, b)
        return round(v, digits) if digits else int(round(v))

    def write(self, type_name, index, town, keypoints, trigger_s, params, note):
        route_id = "%s_%d" % (type_name, index)
        lines = ["# %s route %d of 5: %s." % (type_name, index, note),
                 "name: %s" % route_id,
                 "extends: %s" % type_name,
                 "town: %s" % town,
                 "keypoints: %s" % kp(keypoints),
                 "weather: %d" % self.next_weather(),
                 "trigger: {from: route, s: %g}" % trigger_s]
        if params:
            lines.append("parameters:")
            for key, value in params.items():
                lines.append("  %s: %s" % (key, value))
        os.makedirs(OUT, exist_ok=True)
        with open(os.path.join(OUT, route_id + ".yaml"), "w") as f:
            f.write("\n".join(lines) + "\n")
        self.routes.append((type_name, route_id))


def generate():
    w = Writer()

    def multi(i, lane=0, length=130):
        town, start, heading, avail, offsets = STRAIGHTS_MULTI[i % len(STRAIGHTS_MULTI)]
        return town, straight(start, heading, min(length, avail), offsets[lane]), heading

    def two_way(i, length=130):
        town, start, heading, avail, offsets = STRAIGHTS_TWO_WAY[i % len(STRAIGHTS_TWO_WAY)]
        shift = 140 * (i // len(STRAIGHTS_TWO_WAY))
        h = HEADINGS[heading]
        start = (start[0] + h[0] * shift, start[1])
        return town, straight(start, heading, min(length, avail), offsets[0]), heading

    def signalised(i, t, lane, short=False):
        """`short`: the stop line about 20 m from the route start, as Bench2Drive's Vanilla
        routes (49-62 m, T at 4 m), so that a car starting there meets the light T switched."""
        town, centre, arms, offsets = SIGNALISED[i % len(SIGNALISED)]
        heading = arms[(i // len(SIGNALISED) + i) % len(arms)]
        big = town == "town08_dos_wide"
        off = offsets[0] if lane == "right" else offsets[1]
        before = (38 if big else 22) if short else (60 if big else 45)
        return town, junction_route(centre, heading, t, off, off, before, 45 if big else 35), \
            "%s turn at the signalised junction (%g, %g) of %s, approaching %s" % (
                {"L": "left", "R": "right", "S": "straight"}[t], centre[0], centre[1], town, heading)

    def unsignalised(i, t):
        town, centre, arms, offsets = UNSIGNALISED[i % len(UNSIGNALISED)]
        heading = arms[(i + i // 2) % len(arms)]
        return town, junction_route(centre, heading, t, offsets[0], offsets[0], 45, 35), \
            "%s turn at the unsignalised junction (%g, %g) of %s, approaching %s" % (
                {"L": "left", "R": "right", "S": "straight"}[t], centre[0], centre[1], town, heading)

    def t_junction(i, t):
        candidates = [j for j in T_JUNCTIONS if t in j[3]]
        town, centre, heading, turns, offsets = candidates[i % len(candidates)]
        off = offsets[0] if t == "R" else offsets[1]
        return town, junction_route(centre, heading, t, off, off, 45, 35), \
            "%s turn from the stem of the T-junction (%g, %g) of %s" % (
                {"L": "left", "R": "right"}[t], centre[0], centre[1], town)

    # Group A: obstacles on multi-lane roads (pass in the left lane).
    for i in range(5):
        town, pts, _ = multi(i, lane=0, length=self_len(i, 105, 135))
        w.write("Accident", i + 1, town, pts, 12, {"distance": w.u(40, 44), "direction": "right", "speed": w.u(53, 57)},
                "crash scene in the right lane of %s" % town)
        town, pts, _ = multi(i + 1, lane=0, length=140)
        w.write("ConstructionObstacle", i + 1, town, pts, 12, {"distance": w.u(40, 45), "direction": "right", "speed": w.u(47, 55)},
                "construction site in the right lane of %s" % town)
        town, pts, _ = multi(i + 2, lane=0, length=138)
        w.write("ParkedObstacle", i + 1, town, pts, 11, {"distance": w.u(40, 43), "direction": "right", "speed": w.u(40, 59)},
                "badly parked car in the right lane of %s" % town)
        town, pts, _ = multi(i + 3, lane=0, length=140)
        w.write("HazardAtSideLane", i + 1, town, pts, 12, {"distance": w.u(41, 45), "speed": w.u(32, 59), "bicycle_speed": w.u(6, 12), "bicycle_drive_distance": w.u(40, 80)},
                "two cyclists in the right lane of %s" % town)
    # Two-way variants on the rural road.
    for i in range(5):
        for name, extra in [("AccidentTwoWays", {}), ("ConstructionObstacleTwoWays", {}), ("ParkedObstacleTwoWays", {})]:
            town, pts, _ = two_way(i, length=130)
            p = {"distance": w.u(40, 44), "frequency_min": w.u(32, 63), "frequency_max": w.u(109, 184), "flow_half_length": 60}
            if name != "ParkedObstacleTwoWays":
                # The template's 105 m (catalogue: 1.5 v + 30 m at 50 km/h): the oncoming cars
                # come from beyond the route's end, as in Bench2Drive, not from 50 m past the
                # obstacle, where they appear after the ego has judged the gap.
                del p["flow_half_length"]
            w.write(name, i + 1, town, pts, 12, p, "obstacle on the single-lane two-way road of %s" % town)
        town, pts, _ = two_way(i, length=134)
        w.write("HazardAtSideLaneTwoWays", i + 1, town, pts, 11,
                {"distance": w.u(41, 45), "frequency": w.u(75, 100), "bicycle_speed": w.u(7, 11), "bicycle_drive_distance": w.u(80, 116)},
                "two cyclists on the two-way road of %s" % town)
        town, pts, _ = two_way(i, length=120)
        w.write("InvadingTurn", i + 1, town, pts, 12, {"distance": w.u(50, 60), "offset": w.u(0.18, 0.34, 2)},
                "oncoming cars cross the centre line on %s" % town)
    # VehicleOpensDoorTwoWays, ParkingCutIn, ParkingCrossingPedestrian, ParkingExit: town05's
    # parking lanes (eastbound sw_s: driving lane y = -1.4, parking y = -4.0; x 0..180), and the
    # westbound and north/south streets of the same grid.
    parking_streets = [((15, -1.4), "E"), ((195, -1.4), "E"), ((15, 181.4), "E"), ((345, 1.4), "W"), ((165, 178.6), "W")]
    for i in range(5):
        (sx, sy), heading = parking_streets[i]
        h = HEADINGS[heading]
        pts = [(sx, sy), (sx + h[0] * 140, sy + h[1] * 140)]
        w.write("VehicleOpensDoorTwoWays", i + 1, "town05_parking", pts, 12,
                # The template's flow: the street's 30 km/h, from L = 1.5 v + 30 m = 75 m past the car.
                {"distance": w.u(37, 59), "frequency_min": w.u(30, 40), "frequency_max": w.u(89, 98)},
                "a parked car opens its door on town05_parking")
        w.write("ParkingCutIn", i + 1, "town05_parking", pts, 13, {"direction": "right"},
                "a parked car pulls out on town05_parking")
        w.write("ParkingCrossingPedestrian", i + 1, "town05_parking", pts, 12,
                {"distance": w.u(36, 45), "direction": "right", "crossing_angle": w.u(0, 12)},
                "a walker steps out in front of a parked car on town05_parking")
        w.write("ParkingExit", i + 1, "town05_parking", [(sx + h[0] * 15, sy), (sx + h[0] * 150, sy)], 0,
                {"direction": "right", "front_vehicle_distance": 9, "behind_vehicle_distance": 9},
                "the ego starts in a parking slot on town05_parking")
    # Cut-ins, braking, emergency vehicle, control loss on multi-lane roads.
    for i in range(5):
        town, pts, _ = multi(i, lane=1, length=138)
        w.write("StaticCutIn", i + 1, town, pts, 12, {"distance": w.u(40, 45), "direction": "right"},
                "a car of a queue in the right lane cuts into the left lane on %s" % town)
        town, pts, _ = multi(i + 1, lane=0, length=self_len(i, 100, 145))
        w.write("HardBreakRoute", i + 1, town, pts, 13, {}, "background traffic brakes hard on %s" % town)
        town, pts, _ = multi(i + 2, lane=0, length=self_len(i, 100, 134))
        w.write("ControlLoss", i + 1, town, pts, 12, {}, "debris perturbs the ego on %s" % town)
        town, pts, _ = multi(i + 3, lane=0, length=100)
        w.write("YieldToEmergencyVehicle", i + 1, town, [(pts[0][0], pts[0][1]), pts[1]], 35, {"distance": w.u(26, 30)},
                "an ambulance from behind on %s" % town)
        town, pts, _ = multi(i + 4, lane=0, length=135)
        w.write("DynamicObjectCrossing", i + 1, town, pts, 11,
                {"distance": w.u(40, 50), "direction": "right", "blocker_model": "advertisement", "crossing_angle": w.u(0, 11)},
                "a walker steps out from behind an advertisement on %s" % town)
    # SequentialLaneChange: from the right lane to the left lane(s).
    for i in range(5):
        town, start, heading, avail, offsets = STRAIGHTS_MULTI[i % len(STRAIGHTS_MULTI)]
        h = HEADINGS[heading]
        r = right_of(h)
        a = (start[0] + r[0] * offsets[0], start[1] + r[1] * offsets[0])
        b = (start[0] + h[0] * 120 + r[0] * offsets[-1], start[1] + h[1] * 120 + r[1] * offsets[-1])
        w.write("SequentialLaneChange", i + 1, town, [a, b], 0, {},
                "%d lane change(s) to the left on %s" % (len(offsets) - 1, town))
    # Junction types.
    for i in range(5):
        town, pts, note = signalised(i, "L", "left")
        w.write("SignalizedJunctionLeftTurn", i + 1, town, pts, 5,
                {"flow_speed": w.u(9, 11), "source_dist_interval_min": w.u(15, 24), "source_dist_interval_max": w.u(25, 28), "crossing": 36 if "08" in town else 22}, note)
        town, pts, note = signalised(i + 1, "L", "left")
        w.write("SignalizedJunctionLeftTurnEnterFlow", i + 1, town, pts, 6,
                {"flow_speed": w.u(8, 10), "source_dist_interval_min": w.u(16, 24), "source_dist_interval_max": w.u(25, 30), "crossing": 36 if "08" in town else 22}, note)
        town, pts, note = signalised(i + 2, "R", "right")
        w.write("SignalizedJunctionRightTurn", i + 1, town, pts, 5,
                {"flow_speed": w.u(10, 14), "source_dist_interval_min": w.u(19, 24), "source_dist_interval_max": w.u(26, 38), "crossing": 36 if "08" in town else 22}, note)
        town, pts, note = unsignalised(i, "L")
        w.write("NonSignalizedJunctionLeftTurn", i + 1, town, pts, 4,
                {"flow_speed": w.u(8, 11), "source_dist_interval_min": w.u(15, 24), "source_dist_interval_max": w.u(25, 30)}, note)
        town, pts, note = unsignalised(i + 1, "L")
        w.write("NonSignalizedJunctionLeftTurnEnterFlow", i + 1, town, pts, 6,
                {"flow_speed": w.u(8, 10), "source_dist_interval_min": w.u(15, 19), "source_dist_interval_max": w.u(26, 27)}, note)
        town, pts, note = unsignalised(i + 2, "R")
        w.write("NonSignalizedJunctionRightTurn", i + 1, town, pts, 4,
                {"flow_speed": w.u(8, 14), "source_dist_interval_min": w.u(16, 22), "source_dist_interval_max": w.u(25, 30)}, note)
        town, pts, note = signalised(i + 3, "LSSRR"[i], "left" if "LSSRR"[i] == "L" else "right")
        w.write("OppositeVehicleRunningRedLight", i + 1, town, pts, 6,
                {"direction": ["opposite", "left", "left", "right", "right"][i].replace("opposite", "left"), "crossing": 36 if "08" in town else 22}, note)
        town, pts, note = unsignalised(i + 3, "LLLLR"[i])
        w.write("OppositeVehicleTakingPriority", i + 1, town, pts, 5,
                {"direction": ["right", "right", "right", "right", "left"][i]}, note)
        town, pts, note = signalised(i + 4, "RRRLR"[i], "right" if "RRRLR"[i] == "R" else "left")
        w.write("BlockedIntersection", i + 1, town, pts, 6, {}, note)
        town, pts, note = signalised(i, "SSRRR"[i], "right")
        w.write("PedestrianCrossing", i + 1, town, pts, 6, {}, note)
        town, pts, note = signalised(i + 1, "LLRLL"[i], "left" if "LLRLL"[i] == "L" else "right")
        w.write("VehicleTurningRoute", i + 1, town, pts, 5, {}, note)
        town, pts, note = signalised(i + 2, "LLRLL"[i], "left" if "LLRLL"[i] == "L" else "right")
        w.write("VehicleTurningRoutePedestrian", i + 1, town, pts, 6, {"side": "right" if "LLRLL"[i] == "L" else "left"}, note)
        town, pts, note = signalised(i + 3, "LLLRR"[i], "left" if "LLLRR"[i] == "L" else "right")
        w.write("VanillaSignalizedTurnEncounterGreenLight", i + 1, town, pts, 4, {}, note)
        town, pts, note = signalised(i + 4, "LRRLR"[i], "left" if "LRRLR"[i] == "L" else "right", short=True)
        w.write("VanillaSignalizedTurnEncounterRedLight", i + 1, town, pts, 4, {}, note)
        town, pts, note = t_junction(i, "R")
        w.write("VanillaNonSignalizedTurn", i + 1, town, pts, 4, {}, note)
        town, pts, note = unsignalised(2 * i, "L") if i % 2 == 0 else t_junction(i + 2, "L")
        w.write("VanillaNonSignalizedTurnEncounterStopsign", i + 1, town, pts, 4, {}, note)
        town, pts, note = t_junction(i + 1, "LRLRR"[i])
        w.write("T_Junction", i + 1, town, pts, 22, {}, note)
    # Bicycle flow across the ego's left turn (catalogue C6): the ego drives the arterial's left
    # lane into a1 and turns left into the cross street (3.25 m lanes, x = 200 -/+ 1.625); the
    # cyclists start on the far-side (opposite-direction) bike lane, y = +/-7.75, ahead of the ego
    # and ride straight through a1 towards it, across its turn.
    bike = [("E", (260, 7.75)), ("W", (140, -7.75)), ("E", (280, 7.75)), ("W", (120, -7.75)),
            ("E", (250, 7.75))]
    for i, (heading, source) in enumerate(bike):
        pts = junction_route((200, 0), heading, "L", 1.75, 1.625, 45, 35)
        w.write("CrossingBicycleFlow", i + 1, "town04_arterial", pts, 7,
                {"start_actor_flow_x": source[0], "start_actor_flow_y": source[1], "flow_speed": w.u(8, 12),
                 "source_dist_interval_min": w.u(5, 15), "source_dist_interval_max": w.u(25, 30)},
                "cyclists on the far-side bike lane of the arterial cross the ego's left turn at a1")
    # Highway types on town07 (eastbound lanes y = -1.875, -5.625, -9.375; on-ramp r0 (300,
    # -120) -> h1 (600, 0); off-ramp from the deceleration lane h3..h4 (1400..1600) to x0).
    def ramp_on(t):  # the on-ramp r0_h1, its segment (450.76, -61.71) -> (560.44, -7.87)
        return (round(450.76 + 109.68 * t, 2), round(-61.71 + 53.84 * t, 2))

    def ramp_off(t):  # the off-ramp h4_x0, its segment (1639.56, -7.87) -> (1749.24, -61.71)
        return (round(1639.56 + 109.68 * t, 2), round(-7.87 - 53.84 * t, 2))

    for i in range(5):
        dx = 12 * i
        w.write("HighwayCutIn", i + 1, "town07_highway", [(480 + dx, -5.625), (620 + dx, -5.625)], 4,
                {"other_actor_location_x": round(ramp_on(0.7)[0], 2), "other_actor_location_y": round(ramp_on(0.7)[1], 2), "merge_s": 110 - dx},
                "a car from the on-ramp merges in front of the ego")
        w.write("HighwayExit", i + 1, "town07_highway", [(1450 + dx, -5.625), ramp_off(0.5)], 2,
                {"start_actor_flow_x": 1420 + dx, "start_actor_flow_y": -9.375, "end_actor_flow_x": 1590, "end_actor_flow_y": -9.375,
                 "flow_speed": w.u(10, 15), "source_dist_interval_min": w.u(11, 20), "source_dist_interval_max": w.u(33, 46)},
                "cross the flow in the right lane to take the off-ramp")
        w.write("MergerIntoSlowTraffic", i + 1, "town07_highway", [ramp_on(0.3 + 0.05 * i), (760, -9.375)], 4,
                {"start_actor_flow_x": 500 + dx, "start_actor_flow_y": -9.375, "end_actor_flow_x": 740, "end_actor_flow_y": -9.375,
                 "flow_speed": w.u(9, 10), "source_dist_interval_min": w.u(14, 16), "source_dist_interval_max": w.u(33, 42)},
                "merge from the acceleration lane into a slow flow before the lane drops")
        w.write("MergerIntoSlowTrafficV2", i + 1, "town07_highway", [(480 + dx, -9.375), (660, -9.375)], 4,
                {"start_actor_flow_x": round(ramp_on(0.2 + 0.05 * i)[0], 2), "start_actor_flow_y": round(ramp_on(0.2 + 0.05 * i)[1], 2),
                 "end_actor_flow_x": 640, "end_actor_flow_y": -9.375,
                 "flow_speed": 10, "source_dist_interval_min": w.u(11, 14), "source_dist_interval_max": w.u(30, 34)},
                "a slow flow enters from the on-ramp ahead of the ego")
        w.write("EnterActorFlow", i + 1, "town07_highway", [ramp_on(0.3 + 0.05 * i), (760, -9.375)], 5,
                {"start_actor_flow_x": 480 + dx, "start_actor_flow_y": -9.375, "end_actor_flow_x": 740, "end_actor_flow_y": -9.375,
                 "flow_speed": w.u(12, 19), "source_dist_interval_min": w.u(17, 30), "source_dist_interval_max": w.u(30, 39)},
                "enter the highway into a dense flow")
    # Interurban flows at the rural road's T-junction r2 (900, 300): the bend r1_r2 comes from
    # the south-west (unit (0.803, 0.596)), r2_r3 goes east, the farm road north.
    for i in range(5):
        d = 100 - 8 * i  # along the last straight piece of the bend, (821.22, 159.12) -> r2
        start = (round(898.45 - 0.496 * d, 2), round(294.27 - 0.868 * d, 2))
        w.write("InterurbanActorFlow", i + 1, "town06_rural", [start, (901.38, 360)], 6,
                {"start_actor_flow_x": 1000, "start_actor_flow_y": 301.5, "end_actor_flow_x": 818.78, "end_actor_flow_y": 160.88,
                 "flow_speed": w.u(15, 16), "source_dist_interval_min": w.u(42, 53), "source_dist_interval_max": w.u(78, 98)},
                "turn left off the rural road across a fast oncoming flow")
        w.write("InterurbanAdvancedActorFlow", i + 1, "town06_rural", [(898.62, 360 - 4 * i), (1010, 298.5)], 7,
                {"start_actor_flow_x": 1000, "start_actor_flow_y": 301.5, "end_actor_flow_x": 818.78, "end_actor_flow_y": 160.88,
                 "flow_speed": w.u(16, 18), "source_dist_interval_min": w.u(36, 42), "source_dist_interval_max": w.u(84, 94)},
                "from the farm road, cross the westbound flow and merge into the eastbound one")
    return w


def self_len(i, low, high):
    return low + (high - low) * i // 4


def main():
    w = generate()
    by_type = {}
    for type_name, route_id in w.routes:
        by_type.setdefault(type_name, []).append(route_id)
    header = ("# Generated by generate_bench2drive.py: Bench2Drive's 44 scenario types x 5 routes on\n"
              "# the built-in towns. Each route is a file under bench2drive220/.\n")
    with open(os.path.join(HERE, "bench2drive220.yaml"), "w") as f:
        f.write(header + "name: bench2drive220\nseed: 2026\nbackground: bench2drive  # BackgroundActivity density near the ego (sim/README.md)\nroutes:\n")
        for type_name in sorted(by_type):
            for route_id in by_type[type_name]:
                f.write("  - scenario: bench2drive220/%s.yaml\n" % route_id)
    with open(os.path.join(HERE, "dev10.yaml"), "w") as f:
        f.write("# Generated by generate_bench2drive.py: the ten types of Bench2Drive's Dev10\n"
                "# (drivetransformer_bench2drive_dev10.xml), one route each from bench2drive220.\n"
                "name: dev10\nseed: 2026\nbackground: bench2drive  # BackgroundActivity density near the ego (sim/README.md)\nroutes:\n")
        for type_name in DEV10:
            f.write("  - scenario: bench2drive220/%s.yaml\n" % by_type[type_name][1])
    print(len(w.routes), "routes")


if __name__ == "__main__":
    main()
