# expect: flipped_face_tetrahedron.obj cannot bound an organ: its triangles are not wound consistently
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/flipped_face_tetrahedron.obj, margin_mm: 2}
