<?xml version="1.0" encoding="UTF-8"?>
<!-- town08_dos_wide: a DOS-like town: long straight multi-lane roads and big
     signalised junctions. A 2 x 2 grid of signalised four-ways 400 m apart, each arm 400 m long to
     a dead end, so every road is 1.2 km straight. Three 4.0 m (wide) lanes each way at 13.89 m/s,
     2.5 m sidewalks, crossings; junction radius 15 m.
       j00 (0,0) j10 (400,0) j01 (0,400) j11 (400,400): traffic_light four-ways
       dead ends: w0 (-400,0) e0 (800,0) w1 (-400,400) e1 (800,400)
                  s0 (0,-400) n0 (0,800) s1 (400,-400) n1 (400,800) -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="j00" x="0" y="0" type="traffic_light" tl="j00" radius="15"/>
    <node id="j01" x="0" y="400" type="traffic_light" tl="j01" radius="15"/>
    <node id="j10" x="400" y="0" type="traffic_light" tl="j10" radius="15"/>
    <node id="j11" x="400" y="400" type="traffic_light" tl="j11" radius="15"/>
    <node id="w0" x="-400" y="0" type="dead_end"/>
    <node id="e0" x="800" y="0" type="dead_end"/>
    <node id="w1" x="-400" y="400" type="dead_end"/>
    <node id="e1" x="800" y="400" type="dead_end"/>
    <node id="s0" x="0" y="-400" type="dead_end"/>
    <node id="n0" x="0" y="800" type="dead_end"/>
    <node id="s1" x="400" y="-400" type="dead_end"/>
    <node id="n1" x="400" y="800" type="dead_end"/>
</nodes>
