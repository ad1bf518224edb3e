# expect: emulator.faults: fault 'melt@2': unknown kind 'melt'
reference: {type: fixed, target_mm: [0, 0, 10]}
emulator: {faults: "link_drop@1, melt@2"}
