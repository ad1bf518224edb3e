# expect: 37_second_document.yaml:3:1: a second YAML document; the file must hold one
reference: {type: fixed, target_mm: [0, 0, 10]}
---
steps: 5
