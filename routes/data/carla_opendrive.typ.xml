<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane types for `loopbench import-town`: netconvert (OpenDRIVE input, all lanes imported)
     keeps every lane whose OpenDRIVE type is listed here and not discarded, and names each
     edge's lane types in its type ("sidewalk|shoulder|driving"), as CARLA's own nets (made by
     CARLA's netconvert_carla.py with its opendrive_netconvert.typ.xml) do. routes::RoadNetwork
     reads lane types from that string. Curbs, borders and medians are not lanes for us. -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="driving"       priority="1"  speed="13.89" width="3.50" disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="stop"          priority="1"  speed="13.89" width="3.50" disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="entry"         priority="1"  speed="22.22" width="3.50" disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="exit"          priority="1"  speed="22.22" width="3.50" disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="onRamp"        priority="1"  speed="22.22" width="3.50" disallow="pedestrian bicycle moped rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="offRamp"       priority="1"  speed="22.22" width="3.50" disallow="pedestrian bicycle moped rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="bidirectional" priority="1"  speed="13.89" width="3.50" disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship"/>
    <!-- Parked cars, no traffic: only the custom class, as the built-in towns' parking lanes. -->
    <type id="parking"       priority="0"  speed="1.39"  width="2.50" allow="custom1"/>
    <type id="biking"        priority="-1" speed="5.56"  width="1.50" allow="bicycle"/>
    <type id="sidewalk"      priority="-2" speed="2.78"  width="2.00" allow="pedestrian"/>
    <type id="shoulder"      priority="0"  speed="1.39"  width="1.00" disallow="all"/>
    <type id="restricted"    priority="0"  speed="1.39"  width="3.50" disallow="all"/>
    <type id="none"          priority="0"  speed="1.39"  width="1.00" disallow="all" discard="true"/>
    <type id="border"        priority="0"  speed="1.39"  width="0.10" disallow="all" discard="true"/>
    <type id="median"        priority="0"  speed="1.39"  width="0.10" disallow="all" discard="true"/>
    <type id="curb"          priority="0"  speed="1.39"  width="0.10" disallow="all" discard="true"/>
    <type id="roadWorks"     priority="0"  speed="1.39"  width="3.50" allow="authority"/>
    <type id="tram"          priority="2"  speed="13.89" width="3.50" allow="tram"/>
    <type id="rail"          priority="3"  speed="33.33" width="3.50" allow="rail rail_urban rail_electric rail_fast"/>
</types>
