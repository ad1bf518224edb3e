format: stylet-study/1
scenarios: [../../scenarios/paper/fixed_target_1.yaml]
name: "two\nlines; touch /tmp/stylet_pwned"
