# expect: :2:7: name: cannot name a run folder: it holds a '/'
name: ../../outside
reference: {type: fixed, target_mm: [0, 0, 10]}
