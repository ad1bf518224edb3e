# expect: reference.type: missing; expected one of fixed, line, helix, sinusoid, polyline, csv
name: no_reference
