name: the bedroom cannot be reached, so the coke goes to Jamie
description: >
  Jamie asks the robot to bring Alex a coke. Alex is in the bedroom, but both ways into it
  are blocked (from the living room and from the guest bedroom), so there is no way to him.
  The robot fails, comes back to Jamie and says it cannot get to Alex. Jamie then asks for
  the coke himself.
world: default
events:
  - {do: block, door: door_living_bedroom}
  - {do: block, door: door_bedroom_guest}
turns:
  - user: bring Alex a coke
  - user: then bring the coke to me
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)alex"
    - "(?i)blocked|in the way|obstruct|can't get|cannot get|couldn't get|could not get|no way|can't reach|cannot reach|couldn't reach|could not reach"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
