# expect: realtime.pacing: expected one of auto, wall_clock
reference: {type: fixed, target_mm: [0, 0, 10]}
realtime: {pacing: asap}
