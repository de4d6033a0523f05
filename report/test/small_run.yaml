# A small SD drive for the report's browser test: a 60 m shared road with a stop line at 40 m and
# one or two pedestrians, so a real `mpcb run` of two drives takes seconds. Every key not given
# keeps the default of scenarios/SD.yaml.
scenario: SD
name: SD

road:
  length: 60.0
  stop_line: 40.0

pedestrians:
  count: [1, 2]
  start_time: [0.0, 4.0]
  position: [15.0, 35.0]

end:
  time_limit: 20.0
