<?xml version="1.0" encoding="UTF-8"?>
<!-- The junction's roads with a 2 m sidewalk on each side (lane 0); crossings at the centre. -->
<edges>
    <edge id="west_in" from="west" to="centre" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="west_out" from="centre" to="west" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="east_in" from="east" to="centre" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="east_out" from="centre" to="east" numLanes="2" speed="13.89" priority="2" sidewalkWidth="2.0"/>
    <edge id="north_in" from="north" to="centre" numLanes="1" speed="13.89" priority="1" sidewalkWidth="2.0"/>
    <edge id="north_out" from="centre" to="north" numLanes="1" speed="13.89" priority="1" sidewalkWidth="2.0"/>
    <edge id="south_in" from="south" to="centre" numLanes="1" speed="13.89" priority="1" sidewalkWidth="2.0"/>
    <edge id="south_out" from="centre" to="south" numLanes="1" speed="13.89" priority="1" sidewalkWidth="2.0"/>
</edges>
