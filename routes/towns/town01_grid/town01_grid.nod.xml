<?xml version="1.0" encoding="UTF-8"?>
<!-- town01_grid: a 3x3 grid of junctions 200 m apart, 400 m x 400 m, right-hand traffic.
     Junction coordinates (net frame, x east, y north, metres; netconvert keeps them because
     the net has no projection and the bounding box starts at 0,0):
       nw (0,400)   n (200,400)   ne (400,400)
       w  (0,200)   c (200,200)   e  (400,200)
       sw (0,0)     s (200,0)     se (400,0)
     c is a signalised four-way junction (traffic_light); n, e, s, w are priority T-junctions
     (the straight road through them has priority over the stem that joins from the inside);
     the corners are priority bends. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="sw" x="0.0"   y="0.0"   type="priority"/>
    <node id="s"  x="200.0" y="0.0"   type="priority"/>
    <node id="se" x="400.0" y="0.0"   type="priority"/>
    <node id="w"  x="0.0"   y="200.0" type="priority"/>
    <node id="c"  x="200.0" y="200.0" type="traffic_light" tl="c"/>
    <node id="e"  x="400.0" y="200.0" type="priority"/>
    <node id="nw" x="0.0"   y="400.0" type="priority"/>
    <node id="n"  x="200.0" y="400.0" type="priority"/>
    <node id="ne" x="400.0" y="400.0" type="priority"/>
</nodes>
