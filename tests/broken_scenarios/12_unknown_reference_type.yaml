# expect: reference.type: expected one of fixed, line, helix, sinusoid, polyline, csv, got "spiral"
reference: {type: spiral}
