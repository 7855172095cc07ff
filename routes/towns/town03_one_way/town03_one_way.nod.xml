<?xml version="1.0" encoding="UTF-8"?>
<!-- town03_one_way: downtown one-way grid. A 4 x 4 grid of junctions 120 m apart
     (360 m x 360 m). The perimeter is two-way (one 3.5 m lane each way, sidewalks); the two inner
     streets each way are one-way with two 3.2 m lanes, a 1.5 m bike lane and a sidewalk:
       x = 120 one-way north, x = 240 one-way south, y = 120 one-way east, y = 240 one-way west.
     Inner four-ways: i11 (120,120) and i22 (240,240) signalised (traffic_light),
       i21 (240,120) and i12 (120,240) unsignalised priority four-ways (east-west has priority).
     Perimeter T-junctions are priority (the one-way stem yields); corners are bends. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="sw" x="0" y="0" type="priority"/>
    <node id="w1" x="0" y="120" type="priority"/>
    <node id="w2" x="0" y="240" type="priority"/>
    <node id="nw" x="0" y="360" type="priority"/>
    <node id="s1" x="120" y="0" type="priority"/>
    <node id="i11" x="120" y="120" type="traffic_light" tl="i11"/>
    <node id="i12" x="120" y="240" type="priority"/>
    <node id="n1" x="120" y="360" type="priority"/>
    <node id="s2" x="240" y="0" type="priority"/>
    <node id="i21" x="240" y="120" type="priority"/>
    <node id="i22" x="240" y="240" type="traffic_light" tl="i22"/>
    <node id="n2" x="240" y="360" type="priority"/>
    <node id="se" x="360" y="0" type="priority"/>
    <node id="e1" x="360" y="120" type="priority"/>
    <node id="e2" x="360" y="240" type="priority"/>
    <node id="ne" x="360" y="360" type="priority"/>
</nodes>
