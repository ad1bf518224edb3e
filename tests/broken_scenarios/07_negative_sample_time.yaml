# expect: :2:16: sample_time_s: expected a finite number > 0 and <= 10000000 (s), got "-0.05"
sample_time_s: -0.05
reference: {type: fixed, target_mm: [0, 0, 10]}
