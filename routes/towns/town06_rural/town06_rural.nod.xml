<?xml version="1.0" encoding="UTF-8"?>
<!-- town06_rural: a single-lane two-way rural road. A 1.6 km winding road, one 3.0 m
     lane each way at 22.22 m/s (80 km/h), no sidewalks; each lane's <neigh> is the opposite lane, to
     overtake into.
       r0 (0,0) west end (dead end)
       r1 (500,0) where the straight ends; r1 to r2 a long bend north-east (shape points)
       r2 (900,300) priority T-junction with a farm road (one 2.75 m lane each way) to f (900,500)
       r3 (1300,300) east end (dead end) -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="r0" x="0" y="0" type="dead_end"/>
    <node id="r1" x="500" y="0" type="priority"/>
    <node id="r2" x="900" y="300" type="priority"/>
    <node id="r3" x="1300" y="300" type="dead_end"/>
    <node id="f" x="900" y="500" type="dead_end"/>
</nodes>
