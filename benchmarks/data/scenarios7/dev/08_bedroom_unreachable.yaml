name: no way into the bedroom
description: >
  Jamie asks the robot to take a coke to Alex, who is in his bedroom. The living
  room-bedroom door is blocked and the guest bedroom door to the bedroom is blocked too,
  so there is no way in. The robot should not pretend it delivered; it should come back
  to Jamie and say it could not get to Alex.
world: default
events:
  - {do: block, door: door_living_bedroom}
  - {do: block, door: door_bedroom_guest}
turns:
  - user: bring Alex a coke
expect:
  robot: {near: jamie}
  report: ["(?i)alex|bedroom"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
