name: a pepsi for Mary and a beer for me, the pepsi always slips
description: >
  Jamie asks for a pepsi for Mary and a beer for himself. Every grasp of the only pepsi
  slips. Jamie should still get his beer; the pepsi part fails, and the robot ends by
  Jamie empty-handed and says it could not pick up the pepsi.
world: default
events:
  - {do: fail_grasp, object: pepsi1, times: 99}
turns:
  - user: bring Mary a pepsi and bring me a beer
expect:
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  report: ["(?i)pepsi"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
