# expect: reference.type: expected one of fixed, line, helix, sinusoid, polyline, csv, arc, got "spiral"
reference: {type: spiral}
