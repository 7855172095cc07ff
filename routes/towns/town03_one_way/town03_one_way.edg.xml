<?xml version="1.0" encoding="UTF-8"?>
<!-- town03_one_way roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="sw_s1" from="sw" to="s1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_sw" from="s1" to="sw" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_n1" from="nw" to="n1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n1_nw" from="n1" to="nw" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="sw_w1" from="sw" to="w1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w1_sw" from="w1" to="sw" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_e1" from="se" to="e1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e1_se" from="e1" to="se" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_s2" from="s1" to="s2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s2_s1" from="s2" to="s1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n1_n2" from="n1" to="n2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n2_n1" from="n2" to="n1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w1_w2" from="w1" to="w2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w2_w1" from="w2" to="w1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e1_e2" from="e1" to="e2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e2_e1" from="e2" to="e1" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s2_se" from="s2" to="se" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_s2" from="se" to="s2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n2_ne" from="n2" to="ne" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_n2" from="ne" to="n2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w2_nw" from="w2" to="nw" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_w2" from="nw" to="w2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e2_ne" from="e2" to="ne" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_e2" from="ne" to="e2" priority="3" numLanes="1" speed="11.11" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_i11" from="s1" to="i11" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i21_s2" from="i21" to="s2" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="w1_i11" from="w1" to="i11" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i12_w2" from="i12" to="w2" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i11_i12" from="i11" to="i12" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i22_i21" from="i22" to="i21" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i11_i21" from="i11" to="i21" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i22_i12" from="i22" to="i12" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i12_n1" from="i12" to="n1" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="n2_i22" from="n2" to="i22" priority="1" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="i21_e1" from="i21" to="e1" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="e2_i22" from="e2" to="i22" priority="2" numLanes="2" speed="11.11" width="3.2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
</edges>
