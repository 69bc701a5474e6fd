name: something for Mary that exists nowhere
description: >
  Jamie wants Mary to have some juice; there is none in the flat. The robot does not
  go to Mary empty-handed: it searches, comes back to Jamie and reports.
world: worlds/flat.yaml
turns:
  - user: give Mary some juice
    robot: "(?i)where"
  - user: no idea
expect:
  no_actions: ["give(_, mary, _)", "pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no juice", "(?i)my hand is empty"]
  outcome: failed
