# Bench2Drive T_Junction (catalogue H5): the route's turn at a T-junction is the challenge.
name: T_Junction
type: T_Junction
description: No actors; a turn at a T-junction with its lights or signs and background traffic.
abilities: [traffic_signs]
behaviour:
  wait: {ego_drove: 200}
timeout: 240
criteria: [scenario_timeout]
