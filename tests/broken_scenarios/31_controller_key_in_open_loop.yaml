# expect: controller.horizon: not used when mode is open_loop
mode: open_loop
plant: {driver: multibody}
controller: {horizon: 5}
open_loop:
  profile:
    - [0, 20, 1, 0, 0]
