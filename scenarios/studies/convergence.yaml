# Convergence of the multibody plant, one discretisation parameter at a time: the default insertion (200 mm
# at 20 mm/s) at 3 N and at 7 N on tendon 1, each parameter refined alone from its default by a constant
# ratio, all else at its default. The report gives, per load and parameter, the final tip at every level, the
# changes between levels, the observed order of convergence from each three consecutive levels, the
# Richardson estimate of the default's error, and the estimates summed per group: the error of the default
# discretisation as a whole. Penalties (a stiff spring standing for a rigid guide, or for the uncut tissue at
# the tip) converge to a different, rigid model: their group is reported apart.
#   stylet study run scenarios/studies/convergence.yaml && stylet study report results/studies/convergence
format: stylet-study/1
scenarios: [../multibody/default_insertion.yaml]
factors:
  - key: open_loop.profile
    values: [[[0, 20, 3, 0, 0]], [[0, 20, 7, 0, 0]]]
  - key: plant.solver.max_increment_mm
    values: [0.5, 0.25, 0.125, 0.0625]
    refinement: {ratio: 2}
  - keys: [plant.stylet.shaft_link_count, plant.stylet.shaft_link_length_mm]
    values: [[24, 10], [48, 5], [96, 2.5], [192, 1.25]]
    refinement: {ratio: 2}
  - key: plant.solver.samples_per_link
    values: [2, 4, 8, 16]
    refinement: {ratio: 2}
  - key: plant.solver.angle_tolerance_rad
    values: [1e-8, 1e-10, 1e-12]
    refinement: {ratio: 100}
  - key: plant.tissue.tip_lateral_stiffness_N_per_mm
    values: [2000, 4000, 8000]
    refinement: {ratio: 2, group: penalty}
  - key: plant.tissue.guide_stiffness_N_per_mm2
    values: [20, 40, 80]
    refinement: {ratio: 2, group: penalty}
metrics: [final_position_mm.0, final_position_mm.1, final_position_mm.2, wall_time_s]
convergence: {metrics: [final_position_mm.0, final_position_mm.1, final_position_mm.2]}
