#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job into results/ (a folder per run with log.csv,
# summary.json, scenario.resolved.yaml and plots), printing each table:
#   results/paper/       the paper's scenarios on the geometric plant, against the paper's figures
#   results/multibody/   the Simbody plant: default insertion, closed-loop targets and moving target
#   results/calibration/ stylet calibrate on the default multibody stylet (Sec. II-C, Fig. 5b)
#   results/compare/     stylet compare on the shipped open-loop profiles (Sec. V-B, Fig. 6)
#   results/asymmetry/   the asymmetric stylet's calibration, open and closed loops
#   results/studies/     the studies (scenarios/studies/*.yaml, `stylet study run` and `report`): the
#                        directional asymmetry over 20 mirrored pairs, the tissue study (calibration and closed
#                        loops over Young's modulus 0.02-0.19 N/mm^2), the tip model, the 7 N path over E, and
#                        the convergence of the multibody plant
#   results/camera/      the bench through the rendered camera: calibration of both cameras from rendered
#                        checkerboards, the closed loops through them (the moving target with video.mp4)
#   results/anatomy/     the clinical scenes (scenarios/anatomy/): `stylet plan`, then a straight insertion, the
#                        unconstrained MPC and the constrained MPC along the plan from the chosen hole
#   results/bench/       the bench experiments through the bench driver and its emulator (a pseudo-terminal,
#                        the multibody plant behind it) at 20 Hz in real time, against the same scenarios
#                        simulated directly; the 100 Hz real-time loop over loopback TCP
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh stylet  # the command and its plugins: no test is compiled here
stylet=build/bin/stylet
$stylet run scenarios/paper/*.yaml --out results/paper
$stylet run scenarios/multibody/default_insertion.yaml scenarios/multibody/closed_loop_*.yaml --out results/multibody
$stylet calibrate scenarios/multibody/calibration.yaml --out results/calibration
$stylet compare scenarios/multibody/open_loop_*.yaml --out results/compare
$stylet calibrate scenarios/multibody/asymmetry/calibration_asymmetric.yaml --out results/asymmetry/calibration
$stylet compare scenarios/multibody/asymmetry/open_loop_*.yaml --out results/asymmetry/compare
$stylet run scenarios/multibody/asymmetry/target_*.yaml scenarios/multibody/asymmetry/bench_*.yaml \
  scenarios/multibody/asymmetry/tracking_*.yaml --out results/asymmetry/closed_loop
for study in asymmetry tissue tip_model tissue_paths convergence; do
  $stylet study run scenarios/studies/$study.yaml --out results/studies/$study
  $stylet study report results/studies/$study
done
$stylet camera-calibrate --out results/camera/calibration/bench_cameras.yaml
$stylet run scenarios/camera/closed_loop_fixed_target_*.yaml --out results/camera
$stylet run scenarios/camera/closed_loop_moving_target.yaml --out results/camera/closed_loop_moving_target \
  --set outputs.video=true
echo "video of the multibody moving-target insertion through two cameras: results/camera/closed_loop_moving_target/video.mp4"
# The headline table of the README, from the runs' own summary.json (scripts/update_readme_figures.sh puts it in).
$stylet summarize results/paper/* results/multibody/default_insertion results/multibody/closed_loop_* \
  results/camera/closed_loop_* > results/headline.md
echo "headline table: results/headline.md"
for scene in cervix_geometric cervix_multibody cervix_camera; do
  bash scripts/anatomy_scene.sh scenarios/anatomy/$scene.yaml
done
for scene in prostate_geometric prostate_multibody; do  # the controller's own buffer (docs/anatomy.md)
  bash scripts/anatomy_scene.sh scenarios/anatomy/$scene.yaml --buffer 0.25
done
for scenario in fixed_target_plus_y fixed_target_minus_y moving_target realtime_100hz_tcp; do
  bash scripts/run_on_emulator.sh scenarios/bench/$scenario.yaml --out results/bench/$scenario
done
$stylet bench-compare results/bench/fixed_target_plus_y results/multibody/closed_loop_fixed_target_plus_y \
  results/bench/fixed_target_minus_y results/multibody/closed_loop_fixed_target_minus_y \
  results/bench/moving_target results/multibody/closed_loop_moving_target \
  results/bench/realtime_100hz_tcp results/multibody/closed_loop_moving_target --max-difference-mm 1
