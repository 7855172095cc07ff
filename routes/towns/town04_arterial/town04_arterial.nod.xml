<?xml version="1.0" encoding="UTF-8"?>
<!-- town04_arterial: a two-lane-each-way arterial. An 800 m east-west arterial along
     y = 0 (two 3.5 m lanes each way at 16.67 m/s (60 km/h), a 1.5 m bike lane and a 2.5 m sidewalk
     each side), with cross streets (one 3.25 m lane each way, 11.11 m/s, sidewalks) every 200 m:
       a0 (0,0), a4 (800,0) arterial ends (dead ends)
       a1 (200,0) signalised four-way (traffic_light), cross street to n1 (200,200), s1 (200,-200)
       a2 (400,0) signalised T-junction, stem to the north n2 (400,200)
       a3 (600,0) unsignalised priority T-junction, stem to the south s3 (600,-200)
     Big junction radius 12 m at a1. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="a0" x="0" y="0" type="dead_end"/>
    <node id="a1" x="200" y="0" type="traffic_light" tl="a1" radius="12"/>
    <node id="a2" x="400" y="0" type="traffic_light" tl="a2"/>
    <node id="a3" x="600" y="0" type="priority"/>
    <node id="a4" x="800" y="0" type="dead_end"/>
    <node id="n1" x="200" y="200" type="dead_end"/>
    <node id="s1" x="200" y="-200" type="dead_end"/>
    <node id="n2" x="400" y="200" type="dead_end"/>
    <node id="s3" x="600" y="-200" type="dead_end"/>
</nodes>
