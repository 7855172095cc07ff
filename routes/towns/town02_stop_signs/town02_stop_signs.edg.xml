<?xml version="1.0" encoding="UTF-8"?>
<!-- town02_stop_signs roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="sw_s1" from="sw" to="s1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_sw" from="s1" to="sw" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_s2" from="s1" to="s2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s2_s1" from="s2" to="s1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s2_se" from="s2" to="se" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_s2" from="se" to="s2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_c1" from="w" to="c1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c1_w" from="c1" to="w" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c1_c2" from="c1" to="c2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c2_c1" from="c2" to="c1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c2_e" from="c2" to="e" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_c2" from="e" to="c2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_n1" from="nw" to="n1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n1_nw" from="n1" to="nw" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n1_n2" from="n1" to="n2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n2_n1" from="n2" to="n1" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n2_ne" from="n2" to="ne" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_n2" from="ne" to="n2" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="sw_w" from="sw" to="w" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_sw" from="w" to="sw" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_nw" from="w" to="nw" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_w" from="nw" to="w" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s1_c1" from="s1" to="c1" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c1_s1" from="c1" to="s1" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c1_n1" from="c1" to="n1" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n1_c1" from="n1" to="c1" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s2_c2" from="s2" to="c2" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c2_s2" from="c2" to="s2" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c2_n2" from="c2" to="n2" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n2_c2" from="n2" to="c2" priority="2" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_e" from="se" to="e" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_se" from="e" to="se" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_ne" from="e" to="ne" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_e" from="ne" to="e" priority="3" numLanes="1" speed="8.33" width="3.5" sidewalkWidth="2.0"/>
</edges>
