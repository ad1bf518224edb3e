# expect: name: cannot name a run folder: it is empty
name: ""
reference: {type: fixed, target_mm: [0, 0, 10]}
