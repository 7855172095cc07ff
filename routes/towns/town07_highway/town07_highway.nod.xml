<?xml version="1.0" encoding="UTF-8"?>
<!-- town07_highway: a highway with an on-ramp, an off-ramp and a lane drop. Two
     carriageways 30 m apart, 3.75 m lanes at 33.33 m/s (120 km/h), no pedestrians.
     Eastbound (y = 0), three lanes:
       h0 (0,0) -> h1 (600,0): on-ramp merge; the one-lane ramp from r0 (300,-120) joins as a
          fourth (acceleration) lane, which ends at h2 (850,0) (lane drop back to three)
       h2 -> h3 (1400,0): off-ramp diverge; a fourth (deceleration) lane from h3 to h4 (1600,0),
          where the exit ramp leaves to x0 (1900,-120)
       h4 -> h5 (2200,0): lane drop from three lanes to two at h5
       h5 -> h6 (2800,0) two lanes, dead end
     Westbound (y = 30), three lanes, w0 (2800,30) -> w1 (0,30), no ramps. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="h0" x="0" y="0" type="dead_end"/>
    <node id="h1" x="600" y="0" type="priority"/>
    <node id="h2" x="850" y="0" type="priority"/>
    <node id="h3" x="1400" y="0" type="priority"/>
    <node id="h4" x="1600" y="0" type="priority"/>
    <node id="h5" x="2200" y="0" type="priority"/>
    <node id="h6" x="2800" y="0" type="dead_end"/>
    <node id="r0" x="300" y="-120" type="dead_end"/>
    <node id="x0" x="1900" y="-120" type="dead_end"/>
    <node id="w0" x="2800" y="30" type="dead_end"/>
    <node id="w1" x="0" y="30" type="dead_end"/>
</nodes>
