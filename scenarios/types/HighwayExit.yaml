# Bench2Drive HighwayExit (catalogue F1).
name: HighwayExit
type: HighwayExit
description: Cross a fast lane of traffic to reach the exit.
abilities: [merging]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 10-15
  source_dist_interval_min: {default: 20, unit: m}  # B2D 11-20
  source_dist_interval_max: {default: 50, unit: m}  # B2D 33-46
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
behaviour:
  parallel:
    - background: {remove_road_lane: right}  # the flow's lane (catalogue: RemoveRoadLane(source lane)); on the right in every route
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: true}
end: {ego_left_junction: 1}
timeout: 240
criteria: [scenario_timeout]
