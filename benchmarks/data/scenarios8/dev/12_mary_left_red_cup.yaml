name: Mary leaves before her red cup arrives, then it goes to Jamie
description: >
  Jamie asks the robot to give Mary the red cup from the dining table. The first grasp of
  the cup slips, and meanwhile Mary leaves the house. The robot cannot find her, comes back
  to Jamie and says it could not find Mary. Jamie then asks for the red cup himself.
world: default
events:
  - {do: fail_grasp, object: cup2, times: 1}
  - {when: {step: 2}, do: remove, object: mary}
turns:
  - user: give Mary the red cup
  - user: then bring the red cup to me
expect:
  held: [{by: jamie, type: cup, colour: red}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)mary"
    - "(?i)couldn't|could not|can't find|cannot find|didn't find|did not find|not find|no sign|nowhere"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
