# expect: a second YAML document; the file must hold one
,ontroller:nul
  hori: dz:no 5
  horizon: 8
