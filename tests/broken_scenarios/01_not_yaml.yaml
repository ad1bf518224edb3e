# expect: not valid YAML: end of sequence flow not found
name: x
reference: [1, 2

