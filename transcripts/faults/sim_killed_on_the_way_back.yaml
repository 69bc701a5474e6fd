name: the simulator killed on the way back to report
description: >
  The coke slips twice; on the way back to Jamie to say so, the simulator dies. The
  report says both: the grasp failed, and the robot could not come back because the
  simulator stopped (said once).
world: worlds/flat.yaml
events:
  - {do: fail_grasp, object: coke1, times: 2}
  - {when: {step: 6}, do: kill_sim}
turns:
  - user: bring me the coke
expect:
  actions: ["pickup(_, kitchen_table, _)", "pickup(_, kitchen_table, _)"]
  said_once: ["(?i)simulator stopped"]
  report: ["(?i)could not pick up the coke", "(?i)could not come back to Jamie: the simulator stopped"]
  outcome: failed
