<?xml version="1.0" encoding="UTF-8"?>
<!-- town05_parking: streets with parking lanes. A 3 x 2 grid of junctions 180 m apart
     (360 m x 180 m) with narrow lanes. Every street has, from the right: a 2 m sidewalk (lane 0),
     a 2.4 m parking lane (lane 1, only vehicle class custom1, lane param loopbench.lane_type =
     parking: parked cars, no traffic), one 2.8 m driving lane (lane 2) at 8.33 m/s.
       sw (0,0) se (360,0) nw (0,180) ne (360,180): bends
       s (180,0), n (180,180): priority T-junctions (the stem yields)
       A mid-block crosswalk on the stem at m (180,90): a priority node with a pedestrian crossing. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="sw" x="0" y="0" type="priority"/>
    <node id="s" x="180" y="0" type="priority"/>
    <node id="se" x="360" y="0" type="priority"/>
    <node id="nw" x="0" y="180" type="priority"/>
    <node id="n" x="180" y="180" type="priority"/>
    <node id="ne" x="360" y="180" type="priority"/>
    <node id="m" x="180" y="90" type="priority"/>
</nodes>
