# expect: :4:3: controller.horizn: unknown key
reference: {type: fixed, target_mm: [0, 0, 10]}
controller:
  horizn: 5
