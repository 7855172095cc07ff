<?xml version="1.0" encoding="UTF-8"?>
<!-- town02_stop_signs: stop signs. A 4 x 3 grid of junctions 150 m apart (450 m x 300 m),
     one 3.5 m lane each way at 8.33 m/s (30 km/h), 2 m sidewalks, crossings everywhere.
       c1 (150,150) all-way stop four-way (allway_stop)
       c2 (300,150) two-way stop four-way: the east-west road has priority, the
                    north-south road stops (priority_stop)
       s1 (150,0), s2 (300,0) two-way stop T-junctions: the stem from the north stops
       n1 (150,300), n2 (300,300) unsignalised priority T-junctions: the stem yields
       w (0,150), e (450,150) unsignalised priority T-junctions; corners are bends. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="sw" x="0" y="0" type="priority"/>
    <node id="s1" x="150" y="0" type="priority_stop"/>
    <node id="s2" x="300" y="0" type="priority_stop"/>
    <node id="se" x="450" y="0" type="priority"/>
    <node id="w" x="0" y="150" type="priority"/>
    <node id="c1" x="150" y="150" type="allway_stop"/>
    <node id="c2" x="300" y="150" type="priority_stop"/>
    <node id="e" x="450" y="150" type="priority"/>
    <node id="nw" x="0" y="300" type="priority"/>
    <node id="n1" x="150" y="300" type="priority"/>
    <node id="n2" x="300" y="300" type="priority"/>
    <node id="ne" x="450" y="300" type="priority"/>
</nodes>
