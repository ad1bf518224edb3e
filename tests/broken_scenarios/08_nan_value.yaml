# expect: controller.position_weight: expected a list of 3 finite numbers each >= 0
controller: {position_weight: [100, .nan, 200]}
reference: {type: fixed, target_mm: [0, 0, 10]}
