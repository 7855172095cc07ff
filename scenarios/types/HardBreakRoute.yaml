# Bench2Drive HardBreakRoute (catalogue B4): the background traffic ahead brakes hard.
name: HardBreakRoute
type: HardBreakRoute
description: At T every background car ahead of the ego stops for 10 s, then drives on.
abilities: [emergency_brake]
behaviour:
  sequence:
    - background: {stop_front_vehicles: true}
    - wait: {time: 10}
    - background: {start_front_vehicles: true}
    - wait: {ego_drove: 15}
