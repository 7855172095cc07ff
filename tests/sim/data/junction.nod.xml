<?xml version="1.0" encoding="UTF-8"?>
<!-- A four-way junction with 200 m arms; the centre is a priority junction. -->
<nodes>
    <node id="centre" x="0.0" y="0.0" type="priority"/>
    <node id="north" x="0.0" y="200.0" type="priority"/>
    <node id="south" x="0.0" y="-200.0" type="priority"/>
    <node id="east" x="200.0" y="0.0" type="priority"/>
    <node id="west" x="-200.0" y="0.0" type="priority"/>
</nodes>
