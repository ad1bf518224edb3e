# expect: :3:26: controller.horizn: unknown key for controller.plugin bilinear_mpc; expected one of
reference: {type: fixed, target_mm: [0, 0, 10]}
controller: {horizon: 5, horizn: 6}
