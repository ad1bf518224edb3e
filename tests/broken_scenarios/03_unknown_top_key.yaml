# expect: :2:1: horizn: unknown key; expected one of
horizn: 5
reference: {type: fixed, target_mm: [0, 0, 10]}
