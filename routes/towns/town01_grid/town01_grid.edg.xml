<?xml version="1.0" encoding="UTF-8"?>
<!-- town01_grid roads: every road has two 3.5 m lanes each way at 13.89 m/s (50 km/h) and a
     2 m sidewalk on its right (sidewalkWidth). Edge ids are <from>_<to>; lane 0 is the
     sidewalk, lane 1 the right driving lane, lane 2 the left driving lane. The perimeter has
     priority 3, the stems to the centre junction priority 2. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="sw_s" from="sw" to="s" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s_sw" from="s" to="sw" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s_se" from="s" to="se" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_s" from="se" to="s" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_c" from="w" to="c" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c_w" from="c" to="w" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c_e" from="c" to="e" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_c" from="e" to="c" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_n" from="nw" to="n" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n_nw" from="n" to="nw" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n_ne" from="n" to="ne" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_n" from="ne" to="n" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="sw_w" from="sw" to="w" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_sw" from="w" to="sw" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="w_nw" from="w" to="nw" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="nw_w" from="nw" to="w" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="s_c" from="s" to="c" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c_s" from="c" to="s" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="c_n" from="c" to="n" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="n_c" from="n" to="c" priority="2" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="se_e" from="se" to="e" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_se" from="e" to="se" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="e_ne" from="e" to="ne" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
    <edge id="ne_e" from="ne" to="e" priority="3" numLanes="2" speed="13.89" width="3.5" sidewalkWidth="2.0"/>
</edges>
