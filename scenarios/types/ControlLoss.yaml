# Bench2Drive ControlLoss (catalogue B6): debris perturbs the ego's control.
name: ControlLoss
type: ControlLoss
description: Near each of three debris pieces the ego's throttle and steer get noise.
abilities: [emergency_brake]
actors:
  - {name: debris1, kind: marker, model: debris, spawn: {from: trigger, s: 14, stop_at_junction: true}}
  - {name: debris2, kind: marker, model: debris, spawn: {from: trigger, s: 48, stop_at_junction: true}}
  - {name: debris3, kind: marker, model: debris, spawn: {from: trigger, s: 74, stop_at_junction: true}}
behaviour:
  race:
    - control_noise: {points: [debris1, debris2, debris3], radius: 2, throttle_mean: 0.03, throttle_std: 0.01, steer_mean: 0.055, steer_std: 0.015}
    - wait: {ego_drove: 110}
