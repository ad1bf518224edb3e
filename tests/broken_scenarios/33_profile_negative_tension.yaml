# expect: open_loop.profile: row 1: tensions must be >= 0 N
mode: open_loop
plant: {driver: multibody}
open_loop:
  profile:
    - [0, 20, -1, 0, 0]
