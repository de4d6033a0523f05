# A shared road (SD) with a school zone: 2.5 m/s from s = 40 m to s = 90 m along the ego's
# reference line, then the stop line at 130 m. The zone means nothing to the library: the
# SpeedZone primitive of examples/speed_zone/ and its rule give it its meaning. Every key not
# listed takes the SD default (scenarios/SD.yaml).
scenario: SD
name: SD-school-zone

pedestrians:
  count: [0, 2]

zones:
  - kind: speed_limit
    s_begin: 40.0             # [m] along the ego's reference line
    s_end: 90.0
    value: 2.5                # [m/s] the limit
