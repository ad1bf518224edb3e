# expect: states 4000000 triangles or vertices, more than a mesh may have (300000)
reference: {type: fixed, target_mm: [0, 0, 100]}
anatomy:
  organs:
    pubic_arch: {shape: mesh, file: meshes/four_million_faces_header.ply, margin_mm: 2}
