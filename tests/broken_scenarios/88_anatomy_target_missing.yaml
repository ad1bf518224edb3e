# expect: reference.type: anatomy_target needs anatomy.target_mm
reference: {type: anatomy_target}
