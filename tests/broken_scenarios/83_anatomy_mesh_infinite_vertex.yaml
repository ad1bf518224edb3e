# expect: anatomy.organs.pubic_arch.file: 
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/infinite_vertex.obj, margin_mm: 2}
