# Bench2Drive SequentialLaneChange (catalogue F4): the route itself changes lanes in traffic.
name: SequentialLaneChange
type: SequentialLaneChange
description: No actors; the route needs consecutive lane changes to the left in background traffic.
abilities: [merging]
behaviour:
  wait: {ego_drove: 200}
timeout: 240
criteria: [scenario_timeout]
