name: the remote leaves the house
description: >
  Jamie asks for the remote. When the robot gets into the living room, the only remote
  has been taken out of the house. The robot should give up, come back to Jamie with
  nothing, and say it found no remote and where it looked.
world: default
events:
  - {when: {arrive: living_room}, do: remove, object: remote1}
turns:
  - user: bring me the remote
expect:
  robot: {near: jamie, holding: []}
  report: ["(?i)remote", "(?i)sofa|living"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
