# expect: name: cannot name a run folder: it holds a control character
name: "line\nbreak"
reference: {type: fixed, target_mm: [0, 0, 10]}
