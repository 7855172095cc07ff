<?xml version="1.0" encoding="UTF-8"?>
<!-- The straight road's nodes with one lane each way: no room to overtake. -->
<edges>
    <edge id="eastbound" from="west" to="east" numLanes="1" speed="13.89"/>
    <edge id="westbound" from="east" to="west" numLanes="1" speed="13.89"/>
</edges>
