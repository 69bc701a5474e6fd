name: a grasp that slips twice
description: >
  The beer slips twice; the robot gives up on it, comes back to Jamie and says what it
  tried, where it looked and that its hand is empty.
events:
  - {do: fail_grasp, object: beer1, times: 2}
turns:
  - user: bring me the beer from the cupboard
expect:
  actions: ["pickup(_, cupboard, _)", "pickup(_, cupboard, _)", "moveTo(jamie, study)"]
  no_actions: ["give(_, jamie, _)"]
  robot: {near: jamie, holding: []}
  report: ["(?i)could not pick up the beer from the cupboard", "2 attempts", "(?i)I looked at .*cupboard", "(?i)my hand is empty"]
  outcome: failed
