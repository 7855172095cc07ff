<?xml version="1.0" encoding="UTF-8"?>
<!-- town07_highway roads; edge ids are <from>_<to>. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="h0_h1" from="h0" to="h1" priority="5" numLanes="3" speed="33.33" width="3.75"/>
    <edge id="r0_h1" from="r0" to="h1" priority="1" numLanes="1" speed="22.22" width="3.75" shape="300,-120 450,-60 530,-20.73 560,-12.5 600,-11.25"/>
    <edge id="h1_h2" from="h1" to="h2" priority="5" numLanes="4" speed="33.33" width="3.75"/>
    <edge id="h2_h3" from="h2" to="h3" priority="5" numLanes="3" speed="33.33" width="3.75"/>
    <edge id="h3_h4" from="h3" to="h4" priority="5" numLanes="4" speed="33.33" width="3.75"/>
    <edge id="h4_h5" from="h4" to="h5" priority="5" numLanes="3" speed="33.33" width="3.75"/>
    <edge id="h4_x0" from="h4" to="x0" priority="1" numLanes="1" speed="22.22" width="3.75" shape="1600,-11.25 1640,-12.5 1670,-20.73 1750,-60 1900,-120"/>
    <edge id="h5_h6" from="h5" to="h6" priority="5" numLanes="2" speed="33.33" width="3.75"/>
    <edge id="w0_w1" from="w0" to="w1" priority="5" numLanes="3" speed="33.33" width="3.75"/>
</edges>
