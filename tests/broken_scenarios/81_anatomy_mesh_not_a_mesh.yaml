# expect: anatomy.organs.pubic_arch.file: 
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/not_a_mesh.stl, margin_mm: 2}
