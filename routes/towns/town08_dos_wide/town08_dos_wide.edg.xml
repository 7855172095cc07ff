<?xml version="1.0" encoding="UTF-8"?>
<!-- town08_dos_wide roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="w0_j00" from="w0" to="j00" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j00_w0" from="j00" to="w0" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j00_j10" from="j00" to="j10" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j10_j00" from="j10" to="j00" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j10_e0" from="j10" to="e0" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="e0_j10" from="e0" to="j10" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="w1_j01" from="w1" to="j01" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j01_w1" from="j01" to="w1" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j01_j11" from="j01" to="j11" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j11_j01" from="j11" to="j01" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j11_e1" from="j11" to="e1" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="e1_j11" from="e1" to="j11" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="s0_j00" from="s0" to="j00" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j00_s0" from="j00" to="s0" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j00_j01" from="j00" to="j01" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j01_j00" from="j01" to="j00" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j01_n0" from="j01" to="n0" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="n0_j01" from="n0" to="j01" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="s1_j10" from="s1" to="j10" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j10_s1" from="j10" to="s1" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j10_j11" from="j10" to="j11" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j11_j10" from="j11" to="j10" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="j11_n1" from="j11" to="n1" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
    <edge id="n1_j11" from="n1" to="j11" priority="2" numLanes="3" speed="13.89" width="4.0" sidewalkWidth="2.5"/>
</edges>
