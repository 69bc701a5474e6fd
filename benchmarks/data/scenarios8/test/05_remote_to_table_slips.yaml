name: put the remote on the living table and come back, first grasp slips
description: >
  Jamie asks the robot to put the remote (on the sofa) on the living room table and then
  come back to him. The first grasp of the remote slips. A person expects it to try again,
  leave the remote on the living table and return to Jamie in the study empty-handed.
world: default
events:
  - {do: fail_grasp, object: remote1, times: 1}
turns:
  - user: put the remote on the living room table and then come back to me
expect:
  placed: [{type: remote, on: living_table}]
  robot: {room: study, near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
