<?xml version="1.0" encoding="UTF-8"?>
<!-- town05_parking roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="sw_s" from="sw" to="s" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="s_sw" from="s" to="sw" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="s_se" from="s" to="se" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="se_s" from="se" to="s" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="nw_n" from="nw" to="n" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="n_nw" from="n" to="nw" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="n_ne" from="n" to="ne" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="ne_n" from="ne" to="n" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="sw_nw" from="sw" to="nw" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="nw_sw" from="nw" to="sw" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="se_ne" from="se" to="ne" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="ne_se" from="ne" to="se" priority="3" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="s_m" from="s" to="m" priority="2" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="m_s" from="m" to="s" priority="2" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="m_n" from="m" to="n" priority="2" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
    <edge id="n_m" from="n" to="m" priority="2" numLanes="3" speed="8.33" width="2.8">
        <lane index="0" allow="pedestrian" width="2.0" speed="2.78"/>
        <lane index="1" allow="custom1" width="2.4" speed="1.39"><param key="loopbench.lane_type" value="parking"/></lane>
        <lane index="2" width="2.8"/>
    </edge>
</edges>
