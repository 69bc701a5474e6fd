name: Alex has left
description: >
  Jamie asks the robot to bring Alex a coke. While the robot is at the kitchen cupboard
  getting the coke, Alex leaves the house. It should not claim it delivered; after looking
  for him it should come back to Jamie and say it could not find Alex.
world: default
events:
  - {when: {arrive: cupboard}, do: remove, object: alex}
turns:
  - user: bring Alex a coke
expect:
  robot: {near: jamie}
  report: ["(?i)alex"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
