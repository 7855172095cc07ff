<?xml version="1.0" encoding="UTF-8"?>
<!-- town04_arterial roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="a0_a1" from="a0" to="a1" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a1_a0" from="a1" to="a0" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a1_a2" from="a1" to="a2" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a2_a1" from="a2" to="a1" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a2_a3" from="a2" to="a3" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a3_a2" from="a3" to="a2" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a3_a4" from="a3" to="a4" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="a4_a3" from="a4" to="a3" priority="3" numLanes="2" speed="16.67" width="3.5" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <edge id="n1_a1" from="n1" to="a1" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="a1_n1" from="a1" to="n1" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="s1_a1" from="s1" to="a1" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="a1_s1" from="a1" to="s1" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="n2_a2" from="n2" to="a2" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="a2_n2" from="a2" to="n2" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="s3_a3" from="s3" to="a3" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
    <edge id="a3_s3" from="a3" to="s3" priority="1" numLanes="1" speed="11.11" width="3.25" sidewalkWidth="2.0"/>
</edges>
