<?xml version="1.0" encoding="UTF-8"?>
<!-- town07_highway: connections netconvert would not guess. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="h0_h1" to="h1_h2" fromLane="0" toLane="1"/>
    <connection from="h0_h1" to="h1_h2" fromLane="1" toLane="2"/>
    <connection from="h0_h1" to="h1_h2" fromLane="2" toLane="3"/>
    <connection from="r0_h1" to="h1_h2" fromLane="0" toLane="0"/>
    <connection from="h1_h2" to="h2_h3" fromLane="0" toLane="0"/>
    <connection from="h1_h2" to="h2_h3" fromLane="1" toLane="0"/>
    <connection from="h1_h2" to="h2_h3" fromLane="2" toLane="1"/>
    <connection from="h1_h2" to="h2_h3" fromLane="3" toLane="2"/>
    <connection from="h2_h3" to="h3_h4" fromLane="0" toLane="1"/>
    <connection from="h2_h3" to="h3_h4" fromLane="1" toLane="2"/>
    <connection from="h2_h3" to="h3_h4" fromLane="2" toLane="3"/>
    <connection from="h3_h4" to="h4_x0" fromLane="0" toLane="0"/>
    <connection from="h3_h4" to="h4_h5" fromLane="1" toLane="0"/>
    <connection from="h3_h4" to="h4_h5" fromLane="2" toLane="1"/>
    <connection from="h3_h4" to="h4_h5" fromLane="3" toLane="2"/>
    <connection from="h4_h5" to="h5_h6" fromLane="0" toLane="0"/>
    <connection from="h4_h5" to="h5_h6" fromLane="1" toLane="0"/>
    <connection from="h4_h5" to="h5_h6" fromLane="2" toLane="1"/>
</connections>
