# expect: safety: safety limits: need workspace_min_mm < workspace_max_mm on every axis
reference: {type: fixed, target_mm: [0, 0, 10]}
safety: {workspace_min_mm: [0, 0, 300], workspace_max_mm: [10, 10, 100]}
