name: the beer cannot be picked up
description: >
  Jamie asks for a beer; the only beer is in the cupboard and every grasp of it slips.
  After retrying, the robot should give up, come back to Jamie empty-handed, and say it
  could not pick up the beer.
world: default
events:
  - {do: fail_grasp, object: beer1, times: 99}
turns:
  - user: bring me a beer
expect:
  robot: {near: jamie, holding: []}
  report: ["(?i)beer"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
