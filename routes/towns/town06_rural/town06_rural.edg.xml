<?xml version="1.0" encoding="UTF-8"?>
<!-- town06_rural roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="r0_r1" from="r0" to="r1" priority="3" numLanes="1" speed="22.22" width="3.0"/>
    <edge id="r1_r0" from="r1" to="r0" priority="3" numLanes="1" speed="22.22" width="3.0"/>
    <edge id="r1_r2" from="r1" to="r2" priority="3" numLanes="1" speed="22.22" width="3.0" shape="500,0 620,10 730,60 820,160 900,300"/>
    <edge id="r2_r1" from="r2" to="r1" priority="3" numLanes="1" speed="22.22" width="3.0" shape="900,300 820,160 730,60 620,10 500,0"/>
    <edge id="r2_r3" from="r2" to="r3" priority="3" numLanes="1" speed="22.22" width="3.0"/>
    <edge id="r3_r2" from="r3" to="r2" priority="3" numLanes="1" speed="22.22" width="3.0"/>
    <edge id="r2_f" from="r2" to="f" priority="1" numLanes="1" speed="13.89" width="2.75"/>
    <edge id="f_r2" from="f" to="r2" priority="1" numLanes="1" speed="13.89" width="2.75"/>
</edges>
