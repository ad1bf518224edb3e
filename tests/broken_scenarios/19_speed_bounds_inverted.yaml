# expect: controller.min_insertion_speed_mm_per_s: must be below max_insertion_speed_mm_per_s
controller: {min_insertion_speed_mm_per_s: 30}
reference: {type: fixed, target_mm: [0, 0, 10]}
