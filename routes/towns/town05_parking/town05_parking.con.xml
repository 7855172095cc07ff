<?xml version="1.0" encoding="UTF-8"?>
<!-- town05_parking: connections netconvert would not guess. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <crossing node="m" edges="s_m m_s" priority="1" width="4"/>
</connections>
