name: neither coke can be picked up
description: >
  Jamie asks for a coke. Both cokes stand in the kitchen cupboard, but every grasp of
  either one slips. After trying again the robot gives up, comes back to Jamie with nothing
  in its gripper and says it could not pick up the coke.
world: default
events:
  - {do: fail_grasp, object: coke1, times: 20}
  - {do: fail_grasp, object: coke2, times: 20}
turns:
  - user: bring me a coke
expect:
  robot: {near: jamie, holding: []}
  report:
    - "(?i)coke"
    - "(?i)couldn't|could not|can't|cannot|wasn't able|was not able|unable|failed|slip"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
