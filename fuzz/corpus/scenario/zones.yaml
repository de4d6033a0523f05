scenario: SD
name: SD-zones
zones:
  - {kind: speed_limit, s_begin: 10, s_end: 40, d_right: -3, d_left: 3, value: 4}
