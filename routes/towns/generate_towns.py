#!/usr/bin/env python3
"""Writes the plain-XML sources (nodes, edges, connections, netconvert config) of the built-in
towns town02_stop_signs .. town08_dos_wide into routes/towns/<name>/.

The generated plain XML is committed (it is what the build feeds to netconvert and what a reader
checks); run this script again after changing it. town01_grid is hand-written and not touched.
Coordinates are the net frame (x east, y north, metres): every config disables netconvert's
offset normalisation, so a node at (x, y) here is at (x, y) in the built net.

Usage: routes/towns/generate_towns.py   (writes next to itself)
"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n'
SCHEMA = 'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{}"'


class Town:
    def __init__(self, name, comment, pedestrians=True):
        self.name = name
        self.comment = comment
        self.pedestrians = pedestrians
        self.nodes = []  # (id, x, y, type, extra attributes)
        self.edges = []  # (id, from, to, attributes, lane lines)
        self.connections = []
        self.crossings = []

    def node(self, node_id, x, y, node_type="priority", **extra):
        self.nodes.append((node_id, x, y, node_type, extra))

    def edge(self, from_id, to_id, lanes=1, width=3.5, speed=13.89, priority=2, sidewalk=None,
             bike=None, shape=None, lane_specs=None, edge_id=None):
        attributes = {"from": from_id, "to": to_id, "priority": priority, "numLanes": lanes,
                      "speed": speed, "width": width}
        if sidewalk:
            attributes["sidewalkWidth"] = sidewalk
        if bike:
            attributes["bikeLaneWidth"] = bike
        if shape:
            attributes["shape"] = " ".join(f"{x:g},{y:g}" for x, y in shape)
        self.edges.append((edge_id or f"{from_id}_{to_id}", attributes, lane_specs or []))

    def two_way(self, a, b, **kwargs):
        shape = kwargs.pop("shape", None)
        self.edge(a, b, shape=shape, **kwargs)
        self.edge(b, a, shape=list(reversed(shape)) if shape else None, **kwargs)

    def write(self):
        folder = os.path.join(HERE, self.name)
        os.makedirs(folder, exist_ok=True)
        comment = "\n".join("     " + line if i else line
                            for i, line in enumerate(self.comment.strip().splitlines()))
        with open(os.path.join(folder, self.name + ".nod.xml"), "w") as out:
            out.write(HEADER + f"<!-- {self.name}: {comment} -->\n")
            out.write(f'<nodes {SCHEMA.format("nodes_file.xsd")}>\n')
            for node_id, x, y, node_type, extra in self.nodes:
                more = "".join(f' {k}="{v}"' for k, v in extra.items())
                out.write(f'    <node id="{node_id}" x="{x:g}" y="{y:g}" type="{node_type}"{more}/>\n')
            out.write("</nodes>\n")
        with open(os.path.join(folder, self.name + ".edg.xml"), "w") as out:
            out.write(HEADER + f"<!-- {self.name} roads; edge ids are <from>_<to>. -->\n")
            out.write(f'<edges {SCHEMA.format("edges_file.xsd")}>\n')
            for edge_id, attributes, lane_specs in self.edges:
                text = "".join(f' {k}="{v}"' for k, v in attributes.items())
                if not lane_specs:
                    out.write(f'    <edge id="{edge_id}"{text}/>\n')
                    continue
                out.write(f'    <edge id="{edge_id}"{text}>\n')
                for line in lane_specs:
                    out.write(f"        {line}\n")
                out.write("    </edge>\n")
            out.write("</edges>\n")
        inputs = [f'        <node-files value="{self.name}.nod.xml"/>',
                  f'        <edge-files value="{self.name}.edg.xml"/>']
        if self.connections or self.crossings:
            with open(os.path.join(folder, self.name + ".con.xml"), "w") as out:
                out.write(HEADER + f"<!-- {self.name}: connections netconvert would not guess. -->\n")
                out.write(f'<connections {SCHEMA.format("connections_file.xsd")}>\n')
                for line in self.connections + self.crossings:
                    out.write(f"    {line}\n")
                out.write("</connections>\n")
            inputs.append(f'        <connection-files value="{self.name}.con.xml"/>')
        pedestrian_options = ""
        if self.pedestrians:
            pedestrian_options = ('        <crossings.guess value="true"/>\n'
                                  '        <walkingareas value="true"/>\n')
        with open(os.path.join(folder, self.name + ".netccfg"), "w") as out:
            out.write(HEADER + f"<!-- netconvert options for {self.name}; routes/towns/CMakeLists.txt "
                      "adds the output file. Written by generate_towns.py. -->\n")
            out.write(f'<configuration {SCHEMA.format("netconvertConfiguration.xsd")}>\n')
            out.write("    <input>\n" + "\n".join(inputs) + "\n    </input>\n")
            out.write("    <processing>\n"
                      '        <no-turnarounds value="true"/>\n'
                      '        <offset.disable-normalization value="true"/>\n'
                      '        <junctions.corner-detail value="5"/>\n'
                      '        <rectangular-lane-cut value="false"/>\n'
                      # <neigh> elements: the opposite lane of two-way roads, for overtaking.
                      '        <opposites.guess value="true"/>\n'
                      + pedestrian_options +
                      "    </processing>\n"
                      "    <tls_building>\n"
                      '        <tls.default-type value="static"/>\n'
                      "    </tls_building>\n"
                      "    <report>\n"
                      '        <verbose value="false"/>\n'
                      "    </report>\n"
                      "</configuration>\n")


def town02():
    t = Town("town02_stop_signs", """stop signs. A 4 x 3 grid of junctions 150 m apart (450 m x 300 m),
one 3.5 m lane each way at 8.33 m/s (30 km/h), 2 m sidewalks, crossings everywhere.
  c1 (150,150) all-way stop four-way (allway_stop)
  c2 (300,150) two-way stop four-way: the east-west road has priority, the
               north-south road stops (priority_stop)
  s1 (150,0), s2 (300,0) two-way stop T-junctions: the stem from the north stops
  n1 (150,300), n2 (300,300) unsignalised priority T-junctions: the stem yields
  w (0,150), e (450,150) unsignalised priority T-junctions; corners are bends.""")
    xs, ys = [0, 150, 300, 450], [0, 150, 300]
    names = {(0, 0): "sw", (1, 0): "s1", (2, 0): "s2", (3, 0): "se",
             (0, 1): "w", (1, 1): "c1", (2, 1): "c2", (3, 1): "e",
             (0, 2): "nw", (1, 2): "n1", (2, 2): "n2", (3, 2): "ne"}
    types = {"c1": "allway_stop", "c2": "priority_stop", "s1": "priority_stop", "s2": "priority_stop"}
    for (i, j), name in names.items():
        t.node(name, xs[i], ys[j], types.get(name, "priority"))
    road = dict(lanes=1, width=3.5, speed=8.33, sidewalk=2.0)
    for j in range(3):  # east-west roads; the perimeter and the middle road have priority 3
        for i in range(3):
            t.two_way(names[(i, j)], names[(i + 1, j)], priority=3, **road)
    for i in range(4):  # north-south roads
        for j in range(2):
            perimeter = i in (0, 3)
            t.two_way(names[(i, j)], names[(i, j + 1)], priority=3 if perimeter else 2, **road)
    return t


def town03():
    t = Town("town03_one_way", """downtown one-way grid. A 4 x 4 grid of junctions 120 m apart
(360 m x 360 m). The perimeter is two-way (one 3.5 m lane each way, sidewalks); the two inner
streets each way are one-way with two 3.2 m lanes, a 1.5 m bike lane and a sidewalk:
  x = 120 one-way north, x = 240 one-way south, y = 120 one-way east, y = 240 one-way west.
Inner four-ways: i11 (120,120) and i22 (240,240) signalised (traffic_light),
  i21 (240,120) and i12 (120,240) unsignalised priority four-ways (east-west has priority).
Perimeter T-junctions are priority (the one-way stem yields); corners are bends.""")
    coords = [0, 120, 240, 360]

    def name(i, j):
        corner = {(0, 0): "sw", (3, 0): "se", (0, 3): "nw", (3, 3): "ne"}
        if (i, j) in corner:
            return corner[(i, j)]
        if i in (1, 2) and j in (1, 2):
            return f"i{i}{j}"
        if j == 0:
            return f"s{i}"
        if j == 3:
            return f"n{i}"
        return ("w" if i == 0 else "e") + str(j)

    for i in range(4):
        for j in range(4):
            n = name(i, j)
            node_type = "traffic_light" if n in ("i11", "i22") else "priority"
            extra = {"tl": n} if node_type == "traffic_light" else {}
            t.node(n, coords[i], coords[j], node_type, **extra)
    perimeter = dict(lanes=1, width=3.5, speed=11.11, sidewalk=2.0, priority=3)
    for k in range(3):
        t.two_way(name(k, 0), name(k + 1, 0), **perimeter)
        t.two_way(name(k, 3), name(k + 1, 3), **perimeter)
        t.two_way(name(0, k), name(0, k + 1), **perimeter)
        t.two_way(name(3, k), name(3, k + 1), **perimeter)
    one_way = dict(lanes=2, width=3.2, speed=11.11, sidewalk=2.0, bike=1.5)
    for k in range(3):
        t.edge(name(1, k), name(1, k + 1), priority=1, **one_way)   # x = 120 north
        t.edge(name(2, k + 1), name(2, k), priority=1, **one_way)   # x = 240 south
        t.edge(name(k, 1), name(k + 1, 1), priority=2, **one_way)   # y = 120 east
        t.edge(name(k + 1, 2), name(k, 2), priority=2, **one_way)   # y = 240 west
    return t


def town04():
    t = Town("town04_arterial", """a two-lane-each-way arterial. An 800 m east-west arterial along
y = 0 (two 3.5 m lanes each way at 16.67 m/s (60 km/h), a 1.5 m bike lane and a 2.5 m sidewalk
each side), with cross streets (one 3.25 m lane each way, 11.11 m/s, sidewalks) every 200 m:
  a0 (0,0), a4 (800,0) arterial ends (dead ends)
  a1 (200,0) signalised four-way (traffic_light), cross street to n1 (200,200), s1 (200,-200)
  a2 (400,0) signalised T-junction, stem to the north n2 (400,200)
  a3 (600,0) unsignalised priority T-junction, stem to the south s3 (600,-200)
Big junction radius 12 m at a1.""")
    t.node("a0", 0, 0, "dead_end")
    t.node("a1", 200, 0, "traffic_light", tl="a1", radius=12)
    t.node("a2", 400, 0, "traffic_light", tl="a2")
    t.node("a3", 600, 0, "priority")
    t.node("a4", 800, 0, "dead_end")
    for n, x, y in (("n1", 200, 200), ("s1", 200, -200), ("n2", 400, 200), ("s3", 600, -200)):
        t.node(n, x, y, "dead_end")
    arterial = dict(lanes=2, width=3.5, speed=16.67, sidewalk=2.5, bike=1.5, priority=3)
    for a, b in (("a0", "a1"), ("a1", "a2"), ("a2", "a3"), ("a3", "a4")):
        t.two_way(a, b, **arterial)
    cross = dict(lanes=1, width=3.25, speed=11.11, sidewalk=2.0, priority=1)
    for a, b in (("n1", "a1"), ("s1", "a1"), ("n2", "a2"), ("s3", "a3")):
        t.two_way(a, b, **cross)
    return t


PARKING_LANE = ('<lane index="1" allow="custom1" width="2.4" speed="1.39">'
                '<param key="loopbench.lane_type" value="parking"/></lane>')


def town05():
    t = Town("town05_parking", """streets with parking lanes. A 3 x 2 grid of junctions 180 m apart
(360 m x 180 m) with narrow lanes. Every street has, from the right: a 2 m sidewalk (lane 0),
a 2.4 m parking lane (lane 1, only vehicle class custom1, lane param loopbench.lane_type =
parking: parked cars, no traffic), one 2.8 m driving lane (lane 2) at 8.33 m/s.
  sw (0,0) se (360,0) nw (0,180) ne (360,180): bends
  s (180,0), n (180,180): priority T-junctions (the stem yields)
  A mid-block crosswalk on the stem at m (180,90): a priority node with a pedestrian crossing.""")
    for n, x, y in (("sw", 0, 0), ("s", 180, 0), ("se", 360, 0),
                    ("nw", 0, 180), ("n", 180, 180), ("ne", 360, 180), ("m", 180, 90)):
        t.node(n, x, y, "priority")
    lanes = ['<lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>', PARKING_LANE,
             '<lane index="2" width="2.8"/>']
    street = dict(lanes=3, width=2.8, speed=8.33, lane_specs=lanes)
    for a, b in (("sw", "s"), ("s", "se"), ("nw", "n"), ("n", "ne"), ("sw", "nw"), ("se", "ne")):
        t.two_way(a, b, priority=3, **street)
    for a, b in (("s", "m"), ("m", "n")):
        t.two_way(a, b, priority=2, **street)
    t.crossings.append('<crossing node="m" edges="s_m m_s" priority="1" width="4"/>')
    # The parking lane leads nowhere; the driving lane keeps its guessed connections.
    return t


def town06():
    t = Town("town06_rural", """a single-lane two-way rural road. A 1.6 km winding road, one 3.0 m
lane each way at 22.22 m/s (80 km/h), no sidewalks; each lane's <neigh> is the opposite lane, to
overtake into.
  r0 (0,0) west end (dead end)
  r1 (500,0) where the straight ends; r1 to r2 a long bend north-east (shape points)
  r2 (900,300) priority T-junction with a farm road (one 2.75 m lane each way) to f (900,500)
  r3 (1300,300) east end (dead end)""", pedestrians=False)
    t.node("r0", 0, 0, "dead_end")
    t.node("r1", 500, 0, "priority")
    t.node("r2", 900, 300, "priority")
    t.node("r3", 1300, 300, "dead_end")
    t.node("f", 900, 500, "dead_end")
    road = dict(lanes=1, width=3.0, speed=22.22, priority=3)
    t.two_way("r0", "r1", **road)
    t.two_way("r1", "r2", shape=[(500, 0), (620, 10), (730, 60), (820, 160), (900, 300)], **road)
    t.two_way("r2", "r3", **road)
    t.two_way("r2", "f", lanes=1, width=2.75, speed=13.89, priority=1)
    return t


def town07():
    t = Town("town07_highway", """a highway with an on-ramp, an off-ramp and a lane drop. Two
carriageways 30 m apart, 3.75 m lanes at 33.33 m/s (120 km/h), no pedestrians.
Eastbound (y = 0), three lanes:
  h0 (0,0) -> h1 (600,0): on-ramp merge; the one-lane ramp from r0 (300,-120) joins as a
     fourth (acceleration) lane, which ends at h2 (850,0) (lane drop back to three)
  h2 -> h3 (1400,0): off-ramp diverge; a fourth (deceleration) lane from h3 to h4 (1600,0),
     where the exit ramp leaves to x0 (1900,-120)
  h4 -> h5 (2200,0): lane drop from three lanes to two at h5
  h5 -> h6 (2800,0) two lanes, dead end
Westbound (y = 30), three lanes, w0 (2800,30) -> w1 (0,30), no ramps.""", pedestrians=False)
    for n, x, y, node_type in (("h0", 0, 0, "dead_end"), ("h1", 600, 0, "priority"),
                               ("h2", 850, 0, "priority"), ("h3", 1400, 0, "priority"),
                               ("h4", 1600, 0, "priority"), ("h5", 2200, 0, "priority"),
                               ("h6", 2800, 0, "dead_end"), ("r0", 300, -120, "dead_end"),
                               ("x0", 1900, -120, "dead_end"), ("w0", 2800, 30, "dead_end"),
                               ("w1", 0, 30, "dead_end")):
        t.node(n, x, y, node_type)
    main = dict(width=3.75, speed=33.33, priority=5)
    t.edge("h0", "h1", lanes=3, **main)
    # The ramps' lanes run beside the carriageway into (out of) its fourth lane at y = -13.125
    # (the shape is the lane's left edge): they used to end at y = -5.625 and so lay on main
    # lanes 0 and 1 for their last 40 m, where the flows of the merging scenarios drove.
    t.edge("r0", "h1", lanes=1, width=3.75, speed=22.22, priority=1,
           shape=[(300, -120), (450, -60), (530, -20.73), (560, -12.5), (600, -11.25)])
    t.edge("h1", "h2", lanes=4, **main)
    t.edge("h2", "h3", lanes=3, **main)
    t.edge("h3", "h4", lanes=4, **main)
    t.edge("h4", "h5", lanes=3, **main)
    t.edge("h4", "x0", lanes=1, width=3.75, speed=22.22, priority=1,
           shape=[(1600, -11.25), (1640, -12.5), (1670, -20.73), (1750, -60), (1900, -120)])
    t.edge("h5", "h6", lanes=2, **main)
    t.edge("w0", "w1", lanes=3, **main)
    # Merge: the ramp feeds the new rightmost lane, the main lanes keep theirs.
    for lane in range(3):
        t.connections.append(f'<connection from="h0_h1" to="h1_h2" fromLane="{lane}" toLane="{lane + 1}"/>')
    t.connections.append('<connection from="r0_h1" to="h1_h2" fromLane="0" toLane="0"/>')
    # Lane drop at h2: the acceleration lane merges into the right main lane.
    t.connections.append('<connection from="h1_h2" to="h2_h3" fromLane="0" toLane="0"/>')
    for lane in range(1, 4):
        t.connections.append(f'<connection from="h1_h2" to="h2_h3" fromLane="{lane}" toLane="{lane - 1}"/>')
    # Diverge: the deceleration lane opens on the right, the main lanes keep theirs.
    for lane in range(3):
        t.connections.append(f'<connection from="h2_h3" to="h3_h4" fromLane="{lane}" toLane="{lane + 1}"/>')
    t.connections.append('<connection from="h3_h4" to="h4_x0" fromLane="0" toLane="0"/>')
    for lane in range(1, 4):
        t.connections.append(f'<connection from="h3_h4" to="h4_h5" fromLane="{lane}" toLane="{lane - 1}"/>')
    # Lane drop at h5: the right lane ends and merges left.
    t.connections.append('<connection from="h4_h5" to="h5_h6" fromLane="0" toLane="0"/>')
    t.connections.append('<connection from="h4_h5" to="h5_h6" fromLane="1" toLane="0"/>')
    t.connections.append('<connection from="h4_h5" to="h5_h6" fromLane="2" toLane="1"/>')
    return t


def town08():
    t = Town("town08_dos_wide", """a DOS-like town: long straight multi-lane roads and big
signalised junctions. A 2 x 2 grid of signalised four-ways 400 m apart, each arm 400 m long to
a dead end, so every road is 1.2 km straight. Three 4.0 m (wide) lanes each way at 13.89 m/s,
2.5 m sidewalks, crossings; junction radius 15 m.
  j00 (0,0) j10 (400,0) j01 (0,400) j11 (400,400): traffic_light four-ways
  dead ends: w0 (-400,0) e0 (800,0) w1 (-400,400) e1 (800,400)
             s0 (0,-400) n0 (0,800) s1 (400,-400) n1 (400,800)""")
    for i, x in enumerate((0, 400)):
        for j, y in enumerate((0, 400)):
            t.node(f"j{i}{j}", x, y, "traffic_light", tl=f"j{i}{j}", radius=15)
    ends = (("w0", -400, 0), ("e0", 800, 0), ("w1", -400, 400), ("e1", 800, 400),
            ("s0", 0, -400), ("n0", 0, 800), ("s1", 400, -400), ("n1", 400, 800))
    for n, x, y in ends:
        t.node(n, x, y, "dead_end")
    road = dict(lanes=3, width=4.0, speed=13.89, sidewalk=2.5, priority=2)
    for a, b in (("w0", "j00"), ("j00", "j10"), ("j10", "e0"), ("w1", "j01"), ("j01", "j11"),
                 ("j11", "e1"), ("s0", "j00"), ("j00", "j01"), ("j01", "n0"), ("s1", "j10"),
                 ("j10", "j11"), ("j11", "n1")):
        t.two_way(a, b, **road)
    return t


if __name__ == "__main__":
    for make in (town02, town03, town04, town05, town06, town07, town08):
        make().write()
