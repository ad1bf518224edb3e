# expect: inside_out_tetrahedron.obj cannot bound an organ: it is inside out
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/inside_out_tetrahedron.obj, margin_mm: 2}
