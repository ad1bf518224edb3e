# expect: outputs.video: expected true or false
reference: {type: fixed, target_mm: [0, 0, 10]}
outputs: {video: maybe}
