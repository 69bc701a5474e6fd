name: there and back
description: >
  "Go to the kitchen, then come back to me": the robot starts beside Jamie, where it
  is to end, but the kitchen is a place on its way (a waypoint), so it goes there
  first and then comes back; it does not say there was nothing to do.
world: default
turns:
  - user: go to the kitchen, then come back to me
    robot: '^OK, I will go to the kitchen'
expect:
  robot: {near: jamie}
  actions: ["moveIn(kitchen, study, _)", "moveIn(study, kitchen, _)", "moveTo(jamie, study)"]
  report: "(?i)done: go to the kitchen, then come to you"
  outcome: reached
