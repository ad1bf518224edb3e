# expect: 28_profile_times_not_increasing.yaml:6:5: open_loop.profile: row 2: times must increase
mode: open_loop
plant: {driver: multibody}
open_loop:
  profile:
    - [0, 20, 1, 0, 0]
    - [0, 20, 2, 0, 0]
