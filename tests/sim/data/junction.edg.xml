<?xml version="1.0" encoding="UTF-8"?>
<!-- East-west is the main road (priority 2, two lanes); north-south yields (one lane). -->
<edges>
    <edge id="west_in" from="west" to="centre" numLanes="2" speed="13.89" priority="2"/>
    <edge id="west_out" from="centre" to="west" numLanes="2" speed="13.89" priority="2"/>
    <edge id="east_in" from="east" to="centre" numLanes="2" speed="13.89" priority="2"/>
    <edge id="east_out" from="centre" to="east" numLanes="2" speed="13.89" priority="2"/>
    <edge id="north_in" from="north" to="centre" numLanes="1" speed="13.89" priority="1"/>
    <edge id="north_out" from="centre" to="north" numLanes="1" speed="13.89" priority="1"/>
    <edge id="south_in" from="south" to="centre" numLanes="1" speed="13.89" priority="1"/>
    <edge id="south_out" from="centre" to="south" numLanes="1" speed="13.89" priority="1"/>
</edges>
