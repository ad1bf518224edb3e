# expect: name: cannot name a run folder: it is not valid UTF-8
name: badÿþname
reference: {type: fixed, target_mm: [0, 0, 10]}
