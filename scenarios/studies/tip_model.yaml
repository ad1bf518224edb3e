# The tip models of tip_model_calibration.yaml in the multibody closed loops (the fixed target (0, 25, 180)
# mm and the helix) at the soft tissue and at the phantom, each controller calibrated with its own tip model
# in its own tissue (the calibration run whose tip model, factor and E are this run's). With the cutting
# line the MPC's model (the cut follows the heading) holds; where the tip cuts off its axis, it does not.
#   stylet study run scenarios/studies/tip_model.yaml && stylet study report results/studies/tip_model
format: stylet-study/1
uses: {calibration: tip_model_calibration.yaml}
scenarios: [../multibody/closed_loop_fixed_target_plus_y.yaml, ../multibody/closed_loop_moving_target.yaml]
factors:
  - keys: [plant.tissue.tip_model, plant.tissue.tip_off_axis_stiffness_factor_mm2]
    values: [[cutting_line, 1.69], [force_balance, 1690], [force_balance, 169], [force_balance, 16.9],
             [force_balance, 1.69]]
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.02, 0.19]}
  - key: controller.mapping.calibration_file
    from:
      study: calibration
      file: calibration.yaml
      match: [plant.tissue.tip_model, plant.tissue.tip_off_axis_stiffness_factor_mm2,
              plant.tissue.young_modulus_N_mm2]
