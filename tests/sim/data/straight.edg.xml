<?xml version="1.0" encoding="UTF-8"?>
<!-- Two lanes each way, 50 km/h. -->
<edges>
    <edge id="eastbound" from="west" to="east" numLanes="2" speed="13.89"/>
    <edge id="westbound" from="east" to="west" numLanes="2" speed="13.89"/>
</edges>
