# expect: open_tetrahedron.obj cannot bound an organ: it is not a closed surface
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/open_tetrahedron.obj, margin_mm: 2}
