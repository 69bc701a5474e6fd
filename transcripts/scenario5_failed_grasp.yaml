name: scenario 5, failed grasp
description: >
  After scenario 1 the robot knows a bowl is on the kitchen table. Jamie asks for it;
  the grasp fails twice, so the robot goes back to Jamie and reports the failure.
before: [scenario1_vague_information.yaml]
events:
  - {do: fail_grasp, object: bowl1, times: 2}
turns:
  - user: bring me a bowl
    robot: "(?i)bowl"
expect:
  actions: ["pickup(_, kitchen_table, _)", "pickup(_, kitchen_table, _)"]
  no_actions: ["give(_, jamie, _)"]
  robot: {room: study}
  said: ["(?i)(could not|couldn't|failed).*bowl|bowl.*(could not|couldn't|failed)"]
  outcome: failed
