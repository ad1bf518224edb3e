# expect: reference.type: expected one of fixed, line, helix, sinusoid, polyline, csv, arc, anatomy_target, got "spiral"
reference: {type: spiral}
